#pragma once
// The SpaceNavigator through spacenav_node: /spacenav/offset (geometry_msgs/Vector3) and
// /spacenav/joy (sensor_msgs/Joy, buttons[0] and buttons[1]). Bad messages are logged and dropped.
#include <mutex>
#include <optional>

#include <geometry_msgs/Vector3.h>
#include <ros/ros.h>
#include <sensor_msgs/Joy.h>

#include "transport/teleop_source.hpp"

namespace ilosa::ros_bridge {

class RosTeleopSource final : public transport::TeleopSource {
 public:
  explicit RosTeleopSource(ros::NodeHandle& node);
  std::optional<transport::TeleopReading> latest_offset() override;
  std::optional<transport::ButtonReading> latest_buttons() override;
  long rejected_messages() const;

 private:
  void on_offset(const geometry_msgs::Vector3& msg);
  void on_joy(const sensor_msgs::Joy& msg);
  ros::Subscriber offset_sub_, joy_sub_;
  mutable std::mutex mutex_;
  std::optional<transport::TeleopReading> offset_;
  std::optional<transport::ButtonReading> buttons_;
  // Presses since the last read, so that a press and release between two reads is not lost.
  std::array<bool, 2> pressed_since_read_ = {false, false};
  long rejected_ = 0;
};

}  // namespace ilosa::ros_bridge
