#include "teacher_over_topics.hpp"

#include <chrono>
#include <functional>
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
/// The session's policy period: the in-process teacher acts once per session tick.
constexpr double kPolicyPeriodS = 0.01;

bool wait_until(std::mutex& mutex, double wall_limit_s, const std::function<bool()>& done) {
  const double deadline = steady_s() + wall_limit_s;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (done()) return true;
    }
    if (steady_s() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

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
  command_pub_ = node.advertise<std_msgs::String>(topics::kCommand, 10);
}

void TeacherOverTopics::send_command(const std::string& command) {
  std_msgs::String msg;
  msg.data = command;
  command_pub_.publish(msg);
}

void TeacherOverTopics::on_pose(const geometry_msgs::PoseStamped& msg) {
  const double t = msg.header.stamp.toSec();
  std::lock_guard<std::mutex> lock(mutex_);
  const Eigen::Vector3d p(msg.pose.position.x, msg.pose.position.y, msg.pose.position.z);
  if (have_state_ && t <= state_.time_s) return;  // not newer than the last one
  if (have_state_) {
    const Eigen::Vector3d v = (p - state_.p_WE_m) / (t - state_.time_s);
    state_.V_WE.head<3>() += kVelocityFilter * (v - state_.V_WE.head<3>());
  }
  state_.p_WE_m = p;
  state_.Q_WE = Eigen::Quaterniond(msg.pose.orientation.w, msg.pose.orientation.x,
                                   msg.pose.orientation.y, msg.pose.orientation.z);
  state_.time_s = t;
  have_state_ = true;
  if (mode_ == Mode::kIdle || t < next_period_s_ - 1e-9) return;
  // One period per pose at most; a gap in the poses is not made up with a burst of decisions.
  while (next_period_s_ <= t + 1e-9) next_period_s_ += kPolicyPeriodS;
  if (mode_ == Mode::kDemonstrate && hand_) hand_period();
  if (mode_ == Mode::kRun && run_started_) run_period();
}

void TeacherOverTopics::hand_period() {
  // As teach_in_process does per session tick: done?, plan, then the hand's force, held until
  // the next period (the session's hand input is a force on the TCP).
  if (hand_->finished(state_.time_s)) {
    // The person lets go and ends the recording at once, as teach_in_process does in the same
    // tick: a `ros-ctl stop` would add the wall-clock time of starting a process (about a
    // second of samples at rest at the goal, which change the model).
    let_go();
    send_command("stop");
    demonstration_done_ = true;
    mode_ = Mode::kIdle;
    return;
  }
  hand_->update(state_, kPolicyPeriodS);
  const control::Vector6d F = hand_->wrench(state_);
  geometry_msgs::WrenchStamped w;
  w.header.frame_id = topics::kBaseFrame;
  w.header.stamp = ros::Time(state_.time_s);
  w.wrench.force.x = F[0];
  w.wrench.force.y = F[1];
  w.wrench.force.z = F[2];
  hand_pub_.publish(w);
}

void TeacherOverTopics::run_period() {
  if (state_.time_s >= run_end_s_ - 1e-9) {
    let_go();
    run_done_ = true;
    mode_ = Mode::kIdle;
    return;
  }
  if (!run_correct_) return;
  const tasks::TeleopInput in =
      teacher_.feedback(state_, progress_.value_or(tasks::TaskProgress{}));
  // The offset every period (spacenav_node publishes continuously; the node reads a silent
  // device as zero after 0.5 s), the button on a change.
  geometry_msgs::Vector3 u;
  u.x = in.u.x();
  u.y = in.u.y();
  u.z = in.u.z();
  offset_pub_.publish(u);
  u_sent_ = in.u;
  if (in.goal_pressed != button_down_) {
    sensor_msgs::Joy joy;
    joy.buttons = {in.goal_pressed ? 1 : 0, 0};
    joy_pub_.publish(joy);
    button_down_ = in.goal_pressed;
    if (in.goal_pressed) goal_labels_m_.push_back(state_.p_WE_m);
  }
}

void TeacherOverTopics::let_go() {
  geometry_msgs::WrenchStamped zero;
  zero.header.frame_id = topics::kBaseFrame;
  hand_pub_.publish(zero);
  if (!u_sent_.isZero()) offset_pub_.publish(geometry_msgs::Vector3());
  u_sent_.setZero();
  if (button_down_) {
    sensor_msgs::Joy joy;
    joy.buttons = {0, 0};
    joy_pub_.publish(joy);
    button_down_ = false;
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
  progress_stamp_s_ = j.value("stamp_s", -1.0);
}

void TeacherOverTopics::on_status(const std_msgs::String& msg) {
  const std::string phase = nlohmann::json::parse(msg.data).value("phase", std::string());
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = msg.data;
  if (phase == "demonstrate" && phase_ != "demonstrate" && mode_ == Mode::kDemonstrate && !hand_ &&
      have_state_) {
    // The node records from its next pose on: the hand takes the arm from the state now.
    hand_ = std::make_unique<tasks::DemonstrationHand>(task_, profile_, seed_, demonstration_index_,
                                                       state_);
    next_period_s_ = state_.time_s;
  }
  if (phase == "run" && phase_ != "run" && mode_ == Mode::kRun && !run_started_ && have_state_) {
    // The node took the command and steps the policy from the next pose on: the run's clock
    // starts at the robot's time now.
    run_started_ = true;
    run_end_s_ = state_.time_s + run_duration_s_;
    next_period_s_ = state_.time_s;
    teacher_.begin_episode();
  }
  phase_ = phase;
}

bool TeacherOverTopics::wait_ready(double timeout_s) {
  // A message published before the node's subscriber has connected is lost: wait for it too.
  return wait_until(mutex_, timeout_s, [this] {
    return have_state_ && progress_.has_value() && command_pub_.getNumSubscribers() > 0;
  });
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

std::vector<Eigen::Vector3d> TeacherOverTopics::goal_labels() {
  std::lock_guard<std::mutex> lock(mutex_);
  return goal_labels_m_;
}

bool TeacherOverTopics::demonstrate(int index, double wall_limit_s) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hand_.reset();
    demonstration_index_ = index;
    demonstration_done_ = false;
    next_period_s_ = state_.time_s;
    // A latched status from before the command does not start the hand: the phase must change.
    if (phase_ == "demonstrate") phase_.clear();
    mode_ = Mode::kDemonstrate;
  }
  send_command("demonstrate");
  const bool done = wait_until(mutex_, wall_limit_s,
                               [this] { return demonstration_done_ && phase_ != "demonstrate"; });
  std::lock_guard<std::mutex> lock(mutex_);
  if (!done) let_go();
  mode_ = Mode::kIdle;
  hand_.reset();
  return done;
}

void TeacherOverTopics::expect_run(double duration_s, bool correct) {
  std::lock_guard<std::mutex> lock(mutex_);
  run_duration_s_ = duration_s;
  run_correct_ = correct;
  run_started_ = false;
  run_done_ = false;
  // A latched status from before the command does not start the run: the phase must change.
  if (phase_ == "run") phase_.clear();
  mode_ = Mode::kRun;
}

bool TeacherOverTopics::wait_run(double wall_limit_s) {
  const bool done = wait_until(
      mutex_, wall_limit_s, [this] { return run_done_ && progress_stamp_s_ >= run_end_s_ - 1e-9; });
  std::lock_guard<std::mutex> lock(mutex_);
  if (!done) let_go();
  mode_ = Mode::kIdle;
  return done;
}

}  // namespace ilosa::test
