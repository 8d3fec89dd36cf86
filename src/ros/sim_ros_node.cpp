#include "ros/sim_ros_node.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <thread>

#include <ros/ros.h>
#include <std_msgs/String.h>
#include <std_srvs/Trigger.h>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "control/simbody_panda.hpp"
#include "ros/ros_messages.hpp"
#include "ros/topics.hpp"
#include "tasks/task_registry.hpp"

namespace ilosa::ros_bridge {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

constexpr double kProgressPeriodS = 0.1;
constexpr double kTaskObservePeriodS = 0.01;  // tasks are observed at the policy rate
/// Beyond this lag the loop gives up catching up (the missed ticks are counted) and restarts
/// its schedule, rather than running a burst of ticks faster than real time.
constexpr double kResyncLagS = 0.1;

/// The newest hand wrench, zero once it is older than the timeout (the hand let go).
class HandWrenchSource final : public control::TcpWrenchSource {
 public:
  explicit HandWrenchSource(double timeout_s) : timeout_s_(timeout_s) {}
  void set(const control::Vector6d& F) {
    std::lock_guard<std::mutex> lock(mutex_);
    F_ = F;
    received_ = Clock::now();
    has_ = true;
  }
  control::Vector6d wrench(const control::RobotState&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!has_ || seconds_since(received_) > timeout_s_) return control::Vector6d::Zero();
    return F_;
  }

 private:
  double timeout_s_;
  std::mutex mutex_;
  control::Vector6d F_ = control::Vector6d::Zero();
  Clock::time_point received_;
  bool has_ = false;
};

}  // namespace

void SimRosOptions::validate() const {
  require(std::isfinite(rate_hz) && rate_hz >= 100.0 && rate_hz <= 1000.0,
          "--rate must be in [100, 1000] Hz, got ", rate_hz);
  const double per_ms = 1000.0 / rate_hz;
  require(std::abs(per_ms - std::round(per_ms)) < 1e-9,
          "--rate must divide 1000 Hz (1000, 500, 250, 200, 125, 100), got ", rate_hz);
  require(std::isfinite(joint_state_rate_hz) && joint_state_rate_hz > 0.0 &&
              joint_state_rate_hz <= rate_hz,
          "joint_state_rate_hz must be in (0, --rate], got ", joint_state_rate_hz);
  require(std::isfinite(hand_wrench_timeout_s) && hand_wrench_timeout_s > 0.0,
          "hand_wrench_timeout_s must be > 0, got ", hand_wrench_timeout_s);
  require(std::isfinite(max_hand_force_n) && max_hand_force_n > 0.0,
          "max_hand_force_n must be > 0, got ", max_hand_force_n);
  require(std::isfinite(duration_s) && duration_s >= 0.0, "--seconds must be >= 0, got ",
          duration_s);
}

class SimRosNode::Impl {
 public:
  Impl(ros::NodeHandle& node, const SimRosOptions& options)
      : options_(options), task_(tasks::make_task(options.task)) {
    options_.validate();
    control::SimbodyPandaOptions robot_options = task_->robot_options();
    const int dynamics_steps_per_tick = static_cast<int>(std::lround(1000.0 / options_.rate_hz));
    robot_options.control_period_s = 1.0 / options_.rate_hz;
    robot_options.controller.control_period_s = robot_options.control_period_s;
    robot_options.substeps *= dynamics_steps_per_tick;
    robot_ = std::make_unique<control::SimbodyPanda>(robot_options);
    task_->build_scene(*robot_);
    task_->reset(*robot_);
    hand_ = std::make_shared<HandWrenchSource>(options_.hand_wrench_timeout_s);
    robot_->add_tcp_wrench_source(hand_);

    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    pose_sub_ = node.subscribe(topics::kEquilibriumPose, 1, &Impl::on_pose, this, hints);
    stiffness_sub_ = node.subscribe(topics::kStiffness, 1, &Impl::on_stiffness, this, hints);
    configuration_sub_ =
        node.subscribe(topics::kEquilibriumConfiguration, 1, &Impl::on_configuration, this, hints);
    hand_sub_ = node.subscribe(topics::kHandWrench, 1, &Impl::on_hand, this, hints);
    pose_pub_ = node.advertise<geometry_msgs::PoseStamped>(topics::kCartesianPose, 1);
    joints_pub_ = node.advertise<sensor_msgs::JointState>(topics::kJointStates, 1);
    wrench_pub_ = node.advertise<geometry_msgs::WrenchStamped>(topics::kForceTorqueExt, 1);
    progress_pub_ = node.advertise<std_msgs::String>(topics::kSimProgress, 1, /*latch=*/true);
    reset_srv_ = node.advertiseService(topics::kSimReset, &Impl::on_reset, this);
  }

  SimRosStats run(const std::atomic<bool>& stop) {
    SimRosStats stats;
    const double period_s = robot_->control_period_s();
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
    const long observe_every = std::max(1L, std::lround(kTaskObservePeriodS / period_s));
    const long joints_every =
        std::max(1L, std::lround(1.0 / (options_.joint_state_rate_hz * period_s)));
    const long progress_every = std::max(1L, std::lround(kProgressPeriodS / period_s));
    const long max_ticks =
        options_.duration_s > 0.0 ? std::lround(options_.duration_s / period_s) : -1;
    const Clock::time_point start = Clock::now();
    Clock::time_point next = start;
    epoch_ = ros::Time::now();
    for (long k = 0; (max_ticks < 0 || k < max_ticks) && !stop && ros::ok(); ++k) {
      if (reset_requested_.exchange(false)) reset_task();
      apply_pending_commands(stats);
      try {
        robot_->run_ticks(1);
      } catch (const NumericalError& e) {
        // What the real arm's reflex does to a motion it cannot follow: stop. Here the scene goes
        // back to the start, and the count tells the user.
        ++stats.diverged;
        ROS_ERROR("ilosa sim-ros: %s; the task is reset", e.what());
        reset_task();
      }
      const control::RobotState& s = robot_->state();
      if (k % observe_every == 0) task_->observe(s, *robot_);
      // Stamped with the simulation's clock, as the real controller stamps the robot's state
      // with the time it was measured: when the simulation falls behind the wall clock, a
      // subscriber still knows the time between two states.
      const ros::Time stamp = epoch_ + ros::Duration(static_cast<double>(k + 1) * period_s);
      publish_state(s, stamp, k % joints_every == 0);
      if (k % progress_every == 0) publish_progress(stamp);
      ++stats.ticks;

      next += period;
      const Clock::time_point now = Clock::now();
      if (now > next) {
        const double late_s = std::chrono::duration<double>(now - next).count();
        ++stats.missed_deadlines;
        stats.max_lateness_s = std::max(stats.max_lateness_s, late_s);
        if (late_s > kResyncLagS) next = now;
      } else {
        std::this_thread::sleep_until(next);
      }
    }
    stats.wall_s = seconds_since(start);
    stats.simulated_s = static_cast<double>(stats.ticks) * period_s;
    std::lock_guard<std::mutex> lock(mutex_);
    stats.rejected_messages = rejected_messages_;
    return stats;
  }

 private:
  void reject(const InvalidInput& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++rejected_messages_;
    ROS_WARN_THROTTLE(1.0, "ilosa sim-ros: dropped a message: %s", e.what());
  }
  void on_pose(const geometry_msgs::PoseStamped& msg) {
    try {
      const Pose pose = read_pose(msg, topics::kEquilibriumPose);
      std::lock_guard<std::mutex> lock(mutex_);
      pending_pose_ = pose;
    } catch (const InvalidInput& e) {
      reject(e);
    }
  }
  void on_stiffness(const std_msgs::Float32MultiArray& msg) {
    try {
      const std::array<double, 7> K = read_stiffness(msg, topics::kStiffness);
      std::lock_guard<std::mutex> lock(mutex_);
      pending_stiffness_ = K;
    } catch (const InvalidInput& e) {
      reject(e);
    }
  }
  void on_configuration(const std_msgs::Float32MultiArray& msg) {
    try {
      const control::Vector7d q = read_configuration(msg, topics::kEquilibriumConfiguration);
      std::lock_guard<std::mutex> lock(mutex_);
      pending_configuration_ = q;
    } catch (const InvalidInput& e) {
      reject(e);
    }
  }
  void on_hand(const geometry_msgs::WrenchStamped& msg) {
    try {
      const control::Vector6d F = read_wrench(msg, topics::kHandWrench);
      require(F.head<3>().norm() <= options_.max_hand_force_n, topics::kHandWrench,
              ": wrench.force of ", F.head<3>().norm(), " N is beyond a person's ",
              options_.max_hand_force_n, " N");
      hand_->set(F);
    } catch (const InvalidInput& e) {
      reject(e);
    }
  }
  bool on_reset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
    reset_requested_ = true;
    response.success = true;
    response.message = "task '" + options_.task + "' reset at the next control tick";
    return true;
  }

  void reset_task() {
    task_->reset(*robot_);
    std::lock_guard<std::mutex> lock(mutex_);
    pending_pose_.reset();
    pending_stiffness_.reset();
    pending_configuration_.reset();
  }

  void apply_pending_commands(SimRosStats& stats) {
    std::optional<Pose> pose;
    std::optional<std::array<double, 7>> K;
    std::optional<control::Vector7d> q_ns;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pose.swap(pending_pose_);
      K.swap(pending_stiffness_);
      q_ns.swap(pending_configuration_);
    }
    if (!pose && !K && !q_ns) return;
    control::ImpedanceCommand command = robot_->command();
    if (pose) {
      command.p_WD = pose->p_m;
      command.Q_WD = pose->Q;
    }
    if (K) {
      for (int i = 0; i < 6; ++i) command.stiffness[i] = (*K)[static_cast<std::size_t>(i)];
      command.k_ns_nm_per_rad = (*K)[6];
    }
    if (q_ns) command.q_ns_rad = *q_ns;
    try {
      robot_->set_command(command);
    } catch (const InvalidInput& e) {
      ++stats.rejected_commands;
      ROS_WARN_THROTTLE(1.0, "ilosa sim-ros: the controller refused a command: %s", e.what());
    }
  }

  void publish_state(const control::RobotState& s, const ros::Time& stamp, bool with_joints) {
    geometry_msgs::PoseStamped pose = pose_message(s.p_WE_m, s.Q_WE, topics::kBaseFrame);
    pose.header.stamp = stamp;
    pose_pub_.publish(pose);
    // What a force estimate of the real arm sees: the hand and the task's contacts.
    control::Vector6d F = s.F_ext_WE;
    F.head<3>() += task_->progress().contact_force_W_n;
    geometry_msgs::WrenchStamped wrench = wrench_message(F, topics::kBaseFrame);
    wrench.header.stamp = stamp;
    wrench_pub_.publish(wrench);
    if (with_joints) {
      sensor_msgs::JointState joints = joint_state_message(s);
      joints.header.stamp = stamp;
      joints_pub_.publish(joints);
    }
  }

  void publish_progress(const ros::Time& stamp) {
    const tasks::TaskProgress p = task_->progress();
    nlohmann::json j;
    j["stamp_s"] = stamp.toSec();
    j["task"] = options_.task;
    j["success"] = p.success;
    j["done"] = p.done;
    j["goal_error_m"] = std::isfinite(p.goal_error_m) ? p.goal_error_m : -1.0;
    j["time_s"] = p.time_s;
    j["contact_force_n"] = {p.contact_force_W_n.x(), p.contact_force_W_n.y(),
                            p.contact_force_W_n.z()};
    j["metrics"] = p.metrics;
    std_msgs::String msg;
    msg.data = j.dump();
    progress_pub_.publish(msg);
  }

  SimRosOptions options_;
  ros::Time epoch_;  ///< the ROS time of the simulation's start: stamps are epoch_ + its time
  std::unique_ptr<tasks::Task> task_;
  std::unique_ptr<control::SimbodyPanda> robot_;
  std::shared_ptr<HandWrenchSource> hand_;
  ros::Subscriber pose_sub_, stiffness_sub_, configuration_sub_, hand_sub_;
  ros::Publisher pose_pub_, joints_pub_, wrench_pub_, progress_pub_;
  ros::ServiceServer reset_srv_;
  std::mutex mutex_;
  std::optional<Pose> pending_pose_;
  std::optional<std::array<double, 7>> pending_stiffness_;
  std::optional<control::Vector7d> pending_configuration_;
  std::atomic<bool> reset_requested_{false};
  long rejected_messages_ = 0;
};

SimRosNode::SimRosNode(ros::NodeHandle& node, const SimRosOptions& options)
    : impl_(std::make_unique<Impl>(node, options)) {}
SimRosNode::~SimRosNode() = default;
SimRosStats SimRosNode::run(const std::atomic<bool>& stop) { return impl_->run(stop); }

}  // namespace ilosa::ros_bridge
