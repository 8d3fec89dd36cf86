# The ROS transport: message validation without a master, and the processes on their topics
# against a roscore each test starts itself (tests/ros/ros_test_harness.*). Real-time tests run
# serially so that on 2 cores they do not compete with other tests for the clock.
if(NOT TARGET ilosa::ros)
  return()
endif()

ilosa_add_test(ros_messages_test SOURCES ros_messages_test.cpp DEPS ilosa::ros)

add_library(ilosa_ros_test_harness STATIC ros_test_harness.cpp ros_topic_probe.cpp
  teacher_over_topics.cpp teaching_protocol.cpp)
target_link_libraries(ilosa_ros_test_harness PUBLIC ilosa::ros ilosa::session
  nlohmann_json::nlohmann_json PRIVATE ilosa_compile_options)
target_compile_definitions(ilosa_ros_test_harness PUBLIC ILOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ilosa_ros_test_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ilosa_ros_test_harness PRIVATE ILOSA_PROGRAM="$<TARGET_FILE:ilosa>")

# The processes' tests are plain CTest entries (not discovered one by one): each starts its own
# roscore, and RUN_SERIAL must be known when CMake configures.
function(ilosa_add_ros_process_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ilosa_ros_test_harness nlohmann_json::nlohmann_json
    GTest::gtest_main ilosa_compile_options)
  add_dependencies(${name} ilosa)
  add_test(NAME ros.${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ros.${name} PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
endfunction()

ilosa_add_ros_process_test(sim_ros_test)
ilosa_add_ros_process_test(ros_teaching_test)
