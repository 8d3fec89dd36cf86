#pragma once
// The robot on the topics of TU Delft's franka_human_friendly_controllers (or `ilosa sim-ros`):
// reads /cartesian_pose, /joint_states and /force_torque_ext, writes /equilibrium_pose,
// /stiffness, /equilibrium_configuration and, optionally, /stiffness_ellipsoid. Bad messages
// are logged (throttled) and counted, and never replace the last valid state.
//
// The pose has a callback queue of its own that wait_for_state() serves on the caller's thread:
// a pose is read on the thread that ticks, with no hand-over from the spinner's thread between
// its arrival and the command computed from it. The joints and the wrench go through the
// process's spinner.
#include <mutex>
#include <optional>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include "transport/robot_link.hpp"

namespace ilosa::ros_bridge {

class RosRobotLink final : public transport::RobotLink {
 public:
  RosRobotLink(ros::NodeHandle& node, bool publish_ellipsoid);

  std::optional<transport::RobotSample> latest_state() override;
  bool wait_for_state(double timeout_s) override;
  void send_command(const control::ImpedanceCommand& command) override;
  double now_s() const override;

  /// Messages dropped as invalid so far (all three state topics).
  long rejected_messages() const;

 private:
  void on_pose(const geometry_msgs::PoseStamped& msg);
  void on_joints(const sensor_msgs::JointState& msg);
  void on_wrench(const geometry_msgs::WrenchStamped& msg);

  ros::CallbackQueue pose_queue_;
  ros::Subscriber pose_sub_, joints_sub_, wrench_sub_;
  ros::Publisher pose_pub_, stiffness_pub_, configuration_pub_, ellipsoid_pub_;
  bool publish_ellipsoid_;
  mutable std::mutex mutex_;
  std::optional<transport::RobotSample> latest_;
  long pose_count_ = 0;
  long pose_count_taken_ = 0;
  long rejected_ = 0;
};

}  // namespace ilosa::ros_bridge
