#include "ros/ros_robot_link.hpp"

#include <chrono>

#include "common/errors.hpp"
#include "ros/ros_messages.hpp"
#include "ros/topics.hpp"

namespace ilosa::ros_bridge {

RosRobotLink::RosRobotLink(ros::NodeHandle& node, bool publish_ellipsoid)
    : publish_ellipsoid_(publish_ellipsoid) {
  // A queue of one: only the newest state matters; tcpNoDelay, since Nagle's algorithm would
  // hold a 1 kHz stream of small messages back by up to 40 ms.
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  ros::SubscribeOptions pose_options = ros::SubscribeOptions::create<geometry_msgs::PoseStamped>(
      topics::kCartesianPose, 1,
      [this](const geometry_msgs::PoseStamped::ConstPtr& msg) { on_pose(*msg); },
      ros::VoidConstPtr(), &pose_queue_);
  pose_options.transport_hints = hints;
  pose_sub_ = node.subscribe(pose_options);
  joints_sub_ = node.subscribe(topics::kJointStates, 1, &RosRobotLink::on_joints, this, hints);
  wrench_sub_ = node.subscribe(topics::kForceTorqueExt, 1, &RosRobotLink::on_wrench, this, hints);
  pose_pub_ = node.advertise<geometry_msgs::PoseStamped>(topics::kEquilibriumPose, 1);
  stiffness_pub_ = node.advertise<std_msgs::Float32MultiArray>(topics::kStiffness, 1);
  configuration_pub_ =
      node.advertise<std_msgs::Float32MultiArray>(topics::kEquilibriumConfiguration, 1);
  if (publish_ellipsoid_) {
    ellipsoid_pub_ = node.advertise<visualization_msgs::Marker>(topics::kStiffnessEllipsoid, 1);
  }
}

double RosRobotLink::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void RosRobotLink::on_pose(const geometry_msgs::PoseStamped& msg) {
  try {
    const Pose pose = read_pose(msg, topics::kCartesianPose);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latest_) latest_ = transport::RobotSample{};
    latest_->state.p_WE_m = pose.p_m;
    latest_->state.Q_WE = pose.Q;
    latest_->received_s = now_s();
    latest_->stamp_s = msg.header.stamp.toSec();
    latest_->state.time_s = latest_->received_s;
    ++pose_count_;
    latest_->sequence = pose_count_;
  } catch (const InvalidInput& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "ilosa: dropped a message: %s", e.what());
  }
}

void RosRobotLink::on_joints(const sensor_msgs::JointState& msg) {
  try {
    const control::Vector7d q = read_joint_positions(msg, topics::kJointStates);
    const double width = read_gripper_width(msg);
    std::lock_guard<std::mutex> lock(mutex_);
    // Joint states alone do not make a state: the pose is what the policy needs.
    if (!latest_) return;
    latest_->state.q_rad = q;
    latest_->has_joints = true;
    if (width >= 0.0) latest_->state.gripper_width_m = width;
  } catch (const InvalidInput& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "ilosa: dropped a message: %s", e.what());
  }
}

void RosRobotLink::on_wrench(const geometry_msgs::WrenchStamped& msg) {
  try {
    const control::Vector6d F = read_wrench(msg, topics::kForceTorqueExt);
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latest_) return;
    latest_->state.F_ext_WE = F;
    latest_->state.has_external_wrench = true;
  } catch (const InvalidInput& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_;
    ROS_WARN_THROTTLE(1.0, "ilosa: dropped a message: %s", e.what());
  }
}

std::optional<transport::RobotSample> RosRobotLink::latest_state() {
  std::lock_guard<std::mutex> lock(mutex_);
  pose_count_taken_ = pose_count_;
  return latest_;
}

bool RosRobotLink::wait_for_state(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pose_count_ != pose_count_taken_) return true;
    }
    const double left =
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) return false;
    // Runs the pose callback here, as soon as roscpp's network thread has queued a message.
    pose_queue_.callAvailable(ros::WallDuration(left));
  }
}

void RosRobotLink::send_command(const control::ImpedanceCommand& command) {
  ILOSA_DEMAND(command.p_WD.allFinite() && command.stiffness.allFinite() &&
               command.Q_WD.coeffs().allFinite() && command.q_ns_rad.allFinite());
  // Stiffness and null space first: the pose is what the controller acts on at once, so it
  // should never arrive before the stiffness it was computed with.
  stiffness_pub_.publish(stiffness_message(command));
  configuration_pub_.publish(configuration_message(command.q_ns_rad));
  pose_pub_.publish(pose_message(command.p_WD, command.Q_WD, topics::kBaseFrame));
  if (publish_ellipsoid_) {
    ellipsoid_pub_.publish(stiffness_ellipsoid_message(command, topics::kBaseFrame));
  }
}

long RosRobotLink::rejected_messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_;
}

}  // namespace ilosa::ros_bridge
