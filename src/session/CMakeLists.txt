# The core of an interactive teaching session (docs/session.md): phases, inputs, event log and
# replay, shared by the browser session and the ROS node. No transport, no HTTP, no ROS.
ilosa_add_library(session
  SOURCES
    event_log.cpp
    impedance_conversion.cpp
    recording.cpp
    session_input.cpp
    task_world.cpp
    teaching_session.cpp
  PUBLIC_DEPS ilosa::learners ilosa::tasks ilosa::control ilosa::common Eigen3::Eigen
    nlohmann_json::nlohmann_json)
