#include "teacher_over_topics.hpp"

#include <chrono>
#include <thread>

#include <geometry_msgs/Vector3.h>
#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/Joy.h>
#include <nlohmann/json.hpp>

#include "ros/topics.hpp"

namespace ilosa::test {
namespace {

namespace topics = ros_bridge::topics;
using Clock = std::chrono::steady_clock;

double steady_s() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

/// The velocity estimate's low-pass: a person (and the teacher's damping) sees motion over a few
/// milliseconds, not the jitter of 1 ms differences.
constexpr double kVelocityFilter = 0.1;
constexpr double kPolicyPeriodS = 0.01;

}  // namespace

TeacherOverTopics::TeacherOverTopics(ros::NodeHandle& node, const tasks::Task& task,
                                     const tasks::TeacherProfile& profile, std::uint64_t seed)
    : task_(task), profile_(profile), seed_(seed), teacher_(task, profile, seed) {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  pose_sub_ = node.subscribe(topics::kCartesianPose, 1, &TeacherOverTopics::on_pose, this, hints);
  progress_sub_ = node.subscribe(topics::kSimProgress, 1, &TeacherOverTopics::on_progress, this);
  status_sub_ = node.subscribe(topics::kStatus, 1, &TeacherOverTopics::on_status, this);
  hand_pub_ = node.advertise<geometry_msgs::WrenchStamped>(topics::kHandWrench, 1);
  offset_pub_ = node.advertise<geometry_msgs::Vector3>(topics::kSpacenavOffset, 1);
  joy_pub_ = node.advertise<sensor_msgs::Joy>(topics::kSpacenavJoy, 10);
}

void TeacherOverTopics::on_pose(const geometry_msgs::PoseStamped& msg) {
  const double now = steady_s();
  std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::Vector3d p(msg.pose.position.x, msg.pose.position.y, msg.pose.position.z);
  if (have_state_ && now > last_pose_s_) {
    const Eigen::Vector3d v = (p - state_.p_WE_m) / (now - last_pose_s_);
    state_.V_WE.head<3>() += kVelocityFilter * (v - state_.V_WE.head<3>());
  }
  state_.p_WE_m = p;
  state_.Q_WE = Eigen::Quaterniond(msg.pose.orientation.w, msg.pose.orientation.x,
                                   msg.pose.orientation.y, msg.pose.orientation.z);
  // The wrist's damping would need the angular velocity; 0.5 Nms/rad of it is left out.
  state_.time_s = now;
  last_pose_s_ = now;
  have_state_ = true;
  if (hand_) {
    const control::Vector6d F = hand_->wrench(state_);
    geometry_msgs::WrenchStamped w;
    w.header.frame_id = topics::kBaseFrame;
    w.wrench.force.x = F[0];
    w.wrench.force.y = F[1];
    w.wrench.force.z = F[2];
    w.wrench.torque.x = F[3];
    w.wrench.torque.y = F[4];
    w.wrench.torque.z = F[5];
    hand_pub_.publish(w);
  }
}

void TeacherOverTopics::on_progress(const std_msgs::String& msg) {
  const nlohmann::json j = nlohmann::json::parse(msg.data);
  tasks::TaskProgress p;
  p.success = j["success"];
  p.done = j["done"];
  p.goal_error_m = j["goal_error_m"];
  p.time_s = j["time_s"];
  p.contact_force_W_n =
      Eigen::Vector3d(j["contact_force_n"][0], j["contact_force_n"][1], j["contact_force_n"][2]);
  p.metrics = j["metrics"].get<std::map<std::string, double>>();
  std::lock_guard<std::mutex> lock(mutex_);
  progress_ = p;
}

void TeacherOverTopics::on_status(const std_msgs::String& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = msg.data;
}

bool TeacherOverTopics::wait_ready(double timeout_s) {
  const double deadline = steady_s() + timeout_s;
  while (steady_s() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (have_state_ && progress_) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

control::RobotState TeacherOverTopics::state() {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

tasks::TaskProgress TeacherOverTopics::progress() {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_.value_or(tasks::TaskProgress{});
}

std::optional<std::string> TeacherOverTopics::status() {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void TeacherOverTopics::demonstrate(int index) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hand_ = std::make_shared<tasks::DemonstrationHand>(task_, profile_, seed_, index, state_);
  }
  auto next = Clock::now();
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (hand_->finished(state_.time_s)) break;
      hand_->update(state_, kPolicyPeriodS);
    }
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  hand_.reset();
  geometry_msgs::WrenchStamped zero;
  zero.header.frame_id = topics::kBaseFrame;
  hand_pub_.publish(zero);  // the hand lets go
}

void TeacherOverTopics::correct(double duration_s, bool correct) {
  teacher_.begin_episode();
  auto next = Clock::now();
  const auto end =
      next + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(duration_s));
  bool button_down = false;
  while (Clock::now() < end) {
    const control::RobotState s = state();
    const tasks::TeleopInput in = teacher_.feedback(s, progress());
    if (correct) {
      geometry_msgs::Vector3 u;
      u.x = in.u.x();
      u.y = in.u.y();
      u.z = in.u.z();
      offset_pub_.publish(u);
      if (in.goal_pressed != button_down) {
        sensor_msgs::Joy joy;
        joy.buttons = {in.goal_pressed ? 1 : 0, 0};
        joy_pub_.publish(joy);
        button_down = in.goal_pressed;
      }
    }
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
  }
  geometry_msgs::Vector3 zero;
  offset_pub_.publish(zero);
  if (button_down) {
    sensor_msgs::Joy joy;
    joy.buttons = {0, 0};
    joy_pub_.publish(joy);
  }
}

}  // namespace ilosa::test
