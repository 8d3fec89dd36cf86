# The ROS loop's timing (a program, not Google Benchmark: it measures processes talking over
# topics): /cartesian_pose -> /equilibrium_pose latency of `ilosa ros-node` at N = 1000, and
# `ilosa sim-ros`'s missed deadlines at 1 kHz. Uses the tests' roscore harness.
if(NOT TARGET ilosa::ros OR NOT TARGET ilosa_ros_test_harness)
  return()
endif()
add_executable(ros_latency_bench ros_latency_bench.cpp)
target_link_libraries(ros_latency_bench PRIVATE ilosa_ros_test_harness ilosa::learners
  nlohmann_json::nlohmann_json ilosa_compile_options)
add_dependencies(ros_latency_bench ilosa)
