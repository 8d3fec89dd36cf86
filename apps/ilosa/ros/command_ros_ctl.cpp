// `ilosa ros-ctl demonstrate|stop|train|run|pause|goal|save PATH|reset [--timeout S]`: sends one
// command to a running `ilosa ros-node` on /ilosa/command and waits for its answer on
// /ilosa/status (latched JSON). Prints the status; exits 0 when the session took the command,
// 2 when it refused it (the status's "error" says why) or the text is not a command, 1 when no
// node answers in time.
#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include <ros/ros.h>
#include <std_msgs/String.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "ros/ros_runtime.hpp"
#include "ros/topics.hpp"
#include "transport/remote_command.hpp"

namespace ilosa::app {
namespace {

struct RosCtlArgs {
  std::vector<std::string> words;
  double timeout_s = 5.0;
};

class StatusWatch {
 public:
  explicit StatusWatch(ros::NodeHandle& node)
      : sub_(node.subscribe<std_msgs::String>(
            ros_bridge::topics::kStatus, 10, [this](const std_msgs::String::ConstPtr& msg) {
              try {
                nlohmann::json status = nlohmann::json::parse(msg->data);
                std::lock_guard<std::mutex> lock(mutex_);
                latest_ = std::move(status);
              } catch (const nlohmann::json::exception&) {
                // Not ours: ignored.
              }
            })) {}
  std::optional<nlohmann::json> latest() {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
  }

 private:
  std::mutex mutex_;
  std::optional<nlohmann::json> latest_;
  ros::Subscriber sub_;
};

long commands_received(const nlohmann::json& status) {
  return status.value("commands_received", -1L);
}

void run_ros_ctl(const RosCtlArgs& args) {
  require(args.timeout_s > 0.0 && args.timeout_s <= 600.0, "--timeout must be in (0, 600] s, got ",
          args.timeout_s);
  std::string text;
  for (const std::string& w : args.words) text += (text.empty() ? "" : " ") + w;
  const transport::RemoteCommand command = transport::parse_remote_command(text);

  ros_bridge::RosRuntime runtime("ilosa_ros_ctl", args.timeout_s);
  ros::NodeHandle& node = runtime.node();
  StatusWatch watch(node);
  ros::Publisher pub = node.advertise<std_msgs::String>(ros_bridge::topics::kCommand, 1);
  runtime.start_spinning();

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(args.timeout_s);
  // The node's latched status tells how many commands it has seen; the answer is the first
  // status that counts ours.
  std::optional<nlohmann::json> before;
  while ((pub.getNumSubscribers() == 0 || !(before = watch.latest())) && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (pub.getNumSubscribers() == 0 || !before) {
    std::cerr << "ilosa ros-ctl: no ilosa ros-node answers on " << ros_bridge::topics::kCommand
              << " within " << args.timeout_s << " s\n";
    throw CLI::RuntimeError(1);
  }
  std_msgs::String msg;
  msg.data = transport::to_string(command);
  pub.publish(msg);
  while (Clock::now() < deadline) {
    const std::optional<nlohmann::json> status = watch.latest();
    if (status && commands_received(*status) > commands_received(*before)) {
      std::cout << status->dump() << std::endl;
      const std::string error = status->value("error", std::string());
      if (!error.empty()) {
        std::cerr << "ilosa ros-ctl: the session refused '" << msg.data << "': " << error << "\n";
        throw CLI::RuntimeError(2);
      }
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::cerr << "ilosa ros-ctl: no answer to '" << msg.data << "' within " << args.timeout_s
            << " s\n";
  throw CLI::RuntimeError(1);
}

void add_ros_ctl(CLI::App& app) {
  auto args = std::make_shared<RosCtlArgs>();
  CLI::App* cmd = app.add_subcommand("ros-ctl",
                                     "Send a session command to a running ilosa ros-node: "
                                     "demonstrate|stop|train|run|pause|goal|save PATH|reset");
  cmd->add_option("command", args->words, "The command and, for save, the path")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--timeout", args->timeout_s, "How long to wait for the node (s)")
      ->capture_default_str();
  cmd->callback([args] { run_ros_ctl(*args); });
}

ILOSA_REGISTER_COMMAND(add_ros_ctl);

}  // namespace
}  // namespace ilosa::app
