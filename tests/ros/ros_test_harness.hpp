#pragma once
// What a ROS test starts, it stops, also when it fails: a roscore of its own on a free port of
// 127.0.0.1 (ROS_MASTER_URI points there, ROS_HOME and ROS_LOG_DIR into a fresh temporary
// folder, so nothing touches ~/.ros or another test's master), and child processes
// (`ilosa sim-ros`, `ilosa ros-node`) in process groups of their own. Destructors stop them:
// SIGTERM (SIGINT for roscore), then SIGKILL after a grace period. A test killed without its
// destructors (CTest's timeout) takes its children with it: each gets SIGTERM when it dies.
// ILOSA_KEEP_ROS_TEST_DIR=1 keeps the temporary folder (logs, recordings) for a look afterwards.
#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

namespace ilosa::test {

/// A child process in its own process group, stdout and stderr into `log_path`.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Sends `signal` to the group and waits up to `grace_s`, then kills it; returns the exit
  /// status as waitpid reports it (or -1 if it had to be killed).
  int stop(int signal, double grace_s);
  /// Whether it is still running.
  bool running();
  /// Waits up to `timeout_s` for it to exit by itself; true with `status` set if it did.
  bool wait_exit(double timeout_s, int& status);
  /// Everything it wrote so far.
  std::string log() const;
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string log_path_;
};

/// A roscore on a free port, its environment set for this process and its children.
class RosMaster {
 public:
  RosMaster();
  ~RosMaster();
  RosMaster(const RosMaster&) = delete;
  RosMaster& operator=(const RosMaster&) = delete;
  const std::string& uri() const { return uri_; }
  const std::string& folder() const { return folder_; }

 private:
  std::string folder_;
  std::string uri_;
  std::unique_ptr<ChildProcess> core_;
};

/// A free TCP port on 127.0.0.1 (bound once and released; the caller takes it at once).
int free_port();
/// The built `ilosa` program (ILOSA_PROGRAM, set by CMake).
std::string ilosa_program();

}  // namespace ilosa::test
