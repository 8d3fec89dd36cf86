# The ROS 1 transport (Debian 12's ros-core / libroscpp-dev, found with pkg-config, since
# Debian's roscpp is a catkin-less install with .pc files for every package): message
# conversion and validation, the robot link / teleoperation / command sources on the topics of
# the authors' controllers, the simulated Panda behind those topics, and the process helpers.
# Built only when ROS is found; nothing outside src/ros and apps/ilosa/ros includes ROS headers.
# Not installed with the library package: a consumer of find_package(ilosa) does not need ROS.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ILOSA_ROS1 QUIET IMPORTED_TARGET
    roscpp std_msgs geometry_msgs sensor_msgs visualization_msgs std_srvs)
endif()
if(NOT ILOSA_ROS1_FOUND)
  message(STATUS "ROS 1 (roscpp and the msgs packages) not found: ilosa::ros, sim-ros, ros-node "
                 "and ros-ctl are not built")
  return()
endif()
message(STATUS "ROS 1 found (roscpp ${ILOSA_ROS1_roscpp_VERSION}): building ilosa::ros")

# The messages and their validation on their own, so that a fuzz target (fuzz/) can check the
# validation on plain message structs without the node, the simulation or a roscore.
add_library(ilosa_ros_messages ros_messages.cpp)
add_library(ilosa::ros_messages ALIAS ilosa_ros_messages)
target_include_directories(ilosa_ros_messages PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ilosa_ros_messages
  PUBLIC ilosa::control ilosa::common PkgConfig::ILOSA_ROS1
  PRIVATE ilosa_compile_options)
target_compile_options(ilosa_ros_messages PUBLIC ${ILOSA_ISA_FLAGS})

add_library(ilosa_ros
  ros_runtime.cpp
  ros_robot_link.cpp
  ros_teleop_source.cpp
  ros_command_source.cpp
  sim_ros_node.cpp)
add_library(ilosa::ros ALIAS ilosa_ros)
target_include_directories(ilosa_ros PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ilosa_ros
  PUBLIC ilosa::ros_messages ilosa::transport ilosa::tasks ilosa::control ilosa::common
    PkgConfig::ILOSA_ROS1
  PRIVATE nlohmann_json::nlohmann_json ilosa_compile_options)
target_compile_options(ilosa_ros PUBLIC ${ILOSA_ISA_FLAGS})
