#include "ros_topic_probe.hpp"

#include <chrono>
#include <thread>

#include "ros/topics.hpp"

namespace ilosa::test {

namespace topics = ros_bridge::topics;

void sleep_s(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

TopicProbe::TopicProbe(ros::NodeHandle& node) {
  pose_sub_ = node.subscribe<geometry_msgs::PoseStamped>(
      topics::kCartesianPose, 1, [this](const geometry_msgs::PoseStamped::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex_);
        pose_ = *msg;
        ++pose_count_;
      });
  joints_sub_ = node.subscribe<sensor_msgs::JointState>(
      topics::kJointStates, 1, [this](const sensor_msgs::JointState::ConstPtr& msg) {
        std::lock_guard<std::mutex> lock(mutex_);
        joints_ = *msg;
      });
  progress_sub_ = node.subscribe<std_msgs::String>(topics::kSimProgress, 1,
                                                   [this](const std_msgs::String::ConstPtr& msg) {
                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                     progress_ = msg->data;
                                                   });
  pose_pub = node.advertise<geometry_msgs::PoseStamped>(topics::kEquilibriumPose, 1);
  stiffness_pub = node.advertise<std_msgs::Float32MultiArray>(topics::kStiffness, 1);
  configuration_pub =
      node.advertise<std_msgs::Float32MultiArray>(topics::kEquilibriumConfiguration, 1);
  hand_pub = node.advertise<geometry_msgs::WrenchStamped>(topics::kHandWrench, 1);
}

bool TopicProbe::wait_for_pose(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pose_count_ == 0) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    sleep_s(0.02);
  }
  return true;
}

bool TopicProbe::wait_for_connections(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pose_pub.getNumSubscribers() == 0 || stiffness_pub.getNumSubscribers() == 0 ||
         configuration_pub.getNumSubscribers() == 0 || hand_pub.getNumSubscribers() == 0) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    sleep_s(0.02);
  }
  return true;
}

Eigen::Vector3d TopicProbe::position() {
  std::lock_guard<std::mutex> lock(mutex_);
  return {pose_.pose.position.x, pose_.pose.position.y, pose_.pose.position.z};
}

Eigen::Vector4d TopicProbe::orientation() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto& q = pose_.pose.orientation;
  return {q.w, q.x, q.y, q.z};
}

std::optional<sensor_msgs::JointState> TopicProbe::joints() {
  std::lock_guard<std::mutex> lock(mutex_);
  return joints_;
}

std::optional<std::string> TopicProbe::progress() {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

void TopicProbe::send_pose(const Eigen::Vector3d& p, const Eigen::Vector4d& wxyz) {
  geometry_msgs::PoseStamped msg;
  msg.header.frame_id = topics::kBaseFrame;
  msg.pose.position.x = p.x();
  msg.pose.position.y = p.y();
  msg.pose.position.z = p.z();
  msg.pose.orientation.w = wxyz[0];
  msg.pose.orientation.x = wxyz[1];
  msg.pose.orientation.y = wxyz[2];
  msg.pose.orientation.z = wxyz[3];
  pose_pub.publish(msg);
}

void TopicProbe::send_stiffness(const std::vector<float>& K) {
  std_msgs::Float32MultiArray msg;
  msg.data = K;
  stiffness_pub.publish(msg);
}

void TopicProbe::send_configuration(const std::vector<float>& q) {
  std_msgs::Float32MultiArray msg;
  msg.data = q;
  configuration_pub.publish(msg);
}

void TopicProbe::send_hand(const Eigen::Vector3d& F) {
  geometry_msgs::WrenchStamped msg;
  msg.header.frame_id = topics::kBaseFrame;
  msg.wrench.force.x = F.x();
  msg.wrench.force.y = F.y();
  msg.wrench.force.z = F.z();
  hand_pub.publish(msg);
}

}  // namespace ilosa::test
