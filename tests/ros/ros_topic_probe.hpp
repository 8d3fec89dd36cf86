#pragma once
// A test's own node on the controller's topics: the newest /cartesian_pose, /joint_states and
// /force_torque_ext with counts, and publishers for the learner's topics and the hand.
#include <atomic>
#include <mutex>
#include <optional>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float32MultiArray.h>
#include <std_msgs/String.h>

#include <Eigen/Core>

namespace ilosa::test {

class TopicProbe {
 public:
  explicit TopicProbe(ros::NodeHandle& node);

  /// Waits until a /cartesian_pose arrived (true) or `timeout_s` passed.
  bool wait_for_pose(double timeout_s);
  /// Waits until every publisher has a subscriber (true) or `timeout_s` passed.
  bool wait_for_connections(double timeout_s);
  Eigen::Vector3d position();
  /// The newest TCP orientation as (w, x, y, z).
  Eigen::Vector4d orientation();
  long pose_count() const { return pose_count_; }
  std::optional<sensor_msgs::JointState> joints();
  std::optional<std::string> progress();

  void send_pose(const Eigen::Vector3d& p, const Eigen::Vector4d& wxyz);
  void send_stiffness(const std::vector<float>& K);
  void send_configuration(const std::vector<float>& q);
  void send_hand(const Eigen::Vector3d& F);

  ros::Publisher pose_pub, stiffness_pub, configuration_pub, hand_pub;

 private:
  ros::Subscriber pose_sub_, joints_sub_, progress_sub_;
  std::mutex mutex_;
  std::atomic<long> pose_count_{0};
  geometry_msgs::PoseStamped pose_;
  std::optional<sensor_msgs::JointState> joints_;
  std::optional<std::string> progress_;
};

/// Sleeps `seconds` of wall time.
void sleep_s(double seconds);

}  // namespace ilosa::test
