#include "ros/ros_teleop_source.hpp"

#include <chrono>

#include "common/errors.hpp"
#include "ros/ros_messages.hpp"
#include "ros/topics.hpp"

namespace ilosa::ros_bridge {
namespace {
double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

RosTeleopSource::RosTeleopSource(ros::NodeHandle& node) {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  offset_sub_ =
      node.subscribe(topics::kSpacenavOffset, 1, &RosTeleopSource::on_offset, this, hints);
  // Presses must not be lost between two learner ticks: keep a few.
  joy_sub_ = node.subscribe(topics::kSpacenavJoy, 10, &RosTeleopSource::on_joy, this, hints);
}

void RosTeleopSource::on_offset(const geometry_msgs::Vector3& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    offset_ = transport::TeleopReading{read_offset(msg, topics::kSpacenavOffset), steady_now_s()};
  } catch (const InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "ilosa: dropped a message: %s", e.what());
  }
}

void RosTeleopSource::on_joy(const sensor_msgs::Joy& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    buttons_ = transport::ButtonReading{read_buttons(msg, topics::kSpacenavJoy), steady_now_s()};
    for (std::size_t i = 0; i < 2; ++i) pressed_since_read_[i] |= buttons_->pressed[i];
  } catch (const InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "ilosa: dropped a message: %s", e.what());
  }
}

std::optional<transport::TeleopReading> RosTeleopSource::latest_offset() {
  std::lock_guard<std::mutex> lock(mutex_);
  return offset_;
}

std::optional<transport::ButtonReading> RosTeleopSource::latest_buttons() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!buttons_) return std::nullopt;
  transport::ButtonReading reading = *buttons_;
  for (std::size_t i = 0; i < 2; ++i) reading.pressed[i] |= pressed_since_read_[i];
  pressed_since_read_ = {false, false};
  return reading;
}

long RosTeleopSource::rejected_messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_;
}

}  // namespace ilosa::ros_bridge
