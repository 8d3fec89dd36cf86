# The transport boundary of a robot that lives outside the process: what a front end reads (robot
# state, teleoperation, commands) and writes (impedance commands), and the safety rules between
# them, and the session front end that runs over them (RemoteSession). Plain C++ and Eigen:
# ROS (src/ros) and any later transport implement these interfaces.
ilosa_add_library(transport
  SOURCES
    remote_command.cpp
    command_guard.cpp
    remote_session.cpp
  PUBLIC_DEPS ilosa::session ilosa::control ilosa::common Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
