# The transport boundary of a robot that lives outside the process: what a front end reads (robot
# state, teleoperation, commands) and writes (impedance commands), and the safety rules between
# them, and the session front end that runs over them (RemoteSession). Plain C++ and Eigen:
# ROS (src/ros) and any later transport implement these interfaces.
# A SpaceNavigator read directly goes through Debian's libspnav (spacenavd's client library).
find_path(SPNAV_INCLUDE_DIR spnav.h REQUIRED)
find_library(SPNAV_LIBRARY spnav REQUIRED)
ilosa_add_library(transport
  SOURCES
    remote_command.cpp
    command_guard.cpp
    remote_session.cpp
    spacenav_teleop.cpp
    teleop_inputs.cpp
    spacenav_device.cpp
  PUBLIC_DEPS ilosa::session ilosa::control ilosa::common Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json ${SPNAV_LIBRARY})
target_include_directories(ilosa_transport SYSTEM PRIVATE ${SPNAV_INCLUDE_DIR})
