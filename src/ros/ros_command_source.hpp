#pragma once
// Session commands on /ilosa/command (std_msgs/String, the text of `ilosa ros-ctl`'s arguments),
// and the session's answer on /ilosa/status (std_msgs/String, latched JSON). A topic rather than
// a service because Debian ships no service type with a string argument and a lab's own tools
// (rostopic pub) can send one too. Invalid text is logged and answered on the status topic.
#include <deque>
#include <mutex>
#include <string>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include "transport/remote_command.hpp"

namespace ilosa::ros_bridge {

class RosCommandSource final : public transport::CommandSource {
 public:
  explicit RosCommandSource(ros::NodeHandle& node);
  std::vector<transport::RemoteCommand> take_pending() override;
  /// Publishes the session's status (a JSON object as text) on /ilosa/status, latched.
  void report(const std::string& status_json) override;

 private:
  void on_command(const std_msgs::String& msg);
  ros::Subscriber command_sub_;
  ros::Publisher status_pub_;
  std::mutex mutex_;
  std::deque<transport::RemoteCommand> pending_;
};

}  // namespace ilosa::ros_bridge
