# The transport boundary of a robot that lives outside the process: what a front end reads (robot
# state, teleoperation, commands) and writes (impedance commands), and the safety rules between
# them. Plain C++ and Eigen: ROS (src/ros) and any later transport implement these interfaces.
ilosa_add_library(transport
  SOURCES
    remote_command.cpp
    command_guard.cpp
  PUBLIC_DEPS ilosa::control ilosa::common Eigen3::Eigen)
