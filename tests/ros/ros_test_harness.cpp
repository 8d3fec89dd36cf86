#include "ros_test_harness.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ilosa::test {
namespace {

bool port_answers(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("free_port: socket() failed");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = 0;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length) != 0) {
    ::close(fd);
    throw std::runtime_error("free_port: bind() failed");
  }
  const int port = ntohs(addr.sin_port);
  ::close(fd);
  return port;
}

std::string ilosa_program() { return ILOSA_PROGRAM; }

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& log_path)
    : log_path_(log_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed for " + argv.front());
  if (pid_ == 0) {
    ::setpgid(0, 0);
    // When the test dies without running its destructors (CTest's timeout kills it, or a
    // crash), the kernel sends the child SIGTERM: roscore then stops the master and rosout it
    // started, sim-ros and ros-node exit as on Ctrl-C. (The signal follows the forking thread:
    // children are started from the test's main thread.)
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the test died before prctl took effect
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent, so a stop() right away reaches the group
}

ChildProcess::~ChildProcess() {
  if (!reaped_) stop(SIGTERM, 5.0);
}

bool ChildProcess::running() {
  if (reaped_) return false;
  int status = 0;
  if (::waitpid(pid_, &status, WNOHANG) == pid_) {
    reaped_ = true;
    status_ = status;
    return false;
  }
  return true;
}

bool ChildProcess::wait_exit(double timeout_s, int& status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  status = status_;
  return true;
}

int ChildProcess::stop(int signal, double grace_s) {
  if (reaped_) return status_;
  ::kill(-pid_, signal);
  int status = 0;
  if (wait_exit(grace_s, status)) {
    ::kill(-pid_, SIGKILL);  // whatever the leader left behind in its group
    return status;
  }
  ::kill(-pid_, SIGKILL);
  ::waitpid(pid_, &status, 0);
  reaped_ = true;
  status_ = status;
  return -1;
}

std::string ChildProcess::log() const {
  std::ifstream in(log_path_);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

RosMaster::RosMaster() {
  char pattern[] = "/tmp/ilosa-ros-test-XXXXXX";
  if (::mkdtemp(pattern) == nullptr) throw std::runtime_error("mkdtemp failed");
  folder_ = pattern;
  const int port = free_port();
  uri_ = "http://127.0.0.1:" + std::to_string(port) + "/";
  ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  ::unsetenv("ROS_HOSTNAME");
  ::setenv("ROS_HOME", folder_.c_str(), 1);
  ::setenv("ROS_LOG_DIR", folder_.c_str(), 1);
  core_ = std::make_unique<ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, folder_ + "/roscore.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!port_answers(port)) {
    if (!core_->running() || std::chrono::steady_clock::now() > deadline) {
      const std::string log = core_->log();
      core_.reset();
      throw std::runtime_error("roscore did not start on port " + std::to_string(port) + ":\n" +
                               log);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

RosMaster::~RosMaster() {
  if (core_) core_->stop(SIGINT, 10.0);
  core_.reset();
  if (std::getenv("ILOSA_KEEP_ROS_TEST_DIR") != nullptr) {
    std::fprintf(stderr, "kept %s (ILOSA_KEEP_ROS_TEST_DIR)\n", folder_.c_str());
    return;
  }
  const std::string command = "rm -rf '" + folder_ + "'";
  if (std::system(command.c_str()) != 0) {
    // A leftover temporary folder is not worth failing a test for.
  }
}

}  // namespace ilosa::test
