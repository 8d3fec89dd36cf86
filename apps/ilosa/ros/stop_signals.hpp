#pragma once
// SIGINT and SIGTERM ask a ROS subcommand to stop at its next loop turn (a test harness or
// rosnode kill sends SIGTERM, a person Ctrl-C), so that it always prints its summary and leaves
// the robot with a safe last command.
#include <atomic>

namespace ilosa::app {

/// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& stop_requested();

}  // namespace ilosa::app
