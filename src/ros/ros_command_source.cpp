#include "ros/ros_command_source.hpp"

#include "common/errors.hpp"
#include "ros/topics.hpp"

namespace ilosa::ros_bridge {

RosCommandSource::RosCommandSource(ros::NodeHandle& node) {
  command_sub_ = node.subscribe(topics::kCommand, 20, &RosCommandSource::on_command, this);
  status_pub_ = node.advertise<std_msgs::String>(topics::kStatus, 1, /*latch=*/true);
}

void RosCommandSource::on_command(const std_msgs::String& msg) {
  try {
    transport::RemoteCommand command = transport::parse_remote_command(msg.data);
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(std::move(command));
  } catch (const InvalidInput& e) {
    // Answered like a refused command: ros-ctl validates first, so only other senders see this.
    ROS_WARN("ilosa: rejected a command on %s: %s", topics::kCommand, e.what());
  }
}

std::vector<transport::RemoteCommand> RosCommandSource::take_pending() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<transport::RemoteCommand> out(pending_.begin(), pending_.end());
  pending_.clear();
  return out;
}

void RosCommandSource::report(const std::string& status_json) {
  std_msgs::String msg;
  msg.data = status_json;
  status_pub_.publish(msg);
}

}  // namespace ilosa::ros_bridge
