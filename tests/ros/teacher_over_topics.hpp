#pragma once
// The scripted teacher as a ROS node: it sees the robot only through /cartesian_pose (velocity by
// differences of the poses) and the simulated task's /ilosa/sim/progress, drags the compliant arm
// by publishing its hand on /ilosa/hand_wrench and corrects a run through /spacenav/offset and
// the goal button on /spacenav/joy.
//
// It acts as the same teacher does in-process on the session core (teaching_protocol.cpp), so
// that the two runs differ only by what the topics add: on the robot's clock (the poses' stamps,
// which sim-ros sets from the simulation's time), once per policy period (10 ms) of that clock,
// on the pose that starts the period (callbacks on the spinner's thread). The wall clock of this
// process, the load of the machine and the moments messages arrive do not decide what it does
// or how long a run lasts. A run is timed from the moment the node's status says "run", not
// from when `ros-ctl` returned. Every wait has a wall-clock limit.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "control/robot.hpp"
#include "tasks/demonstration_hand.hpp"
#include "tasks/task.hpp"
#include "tasks/teacher.hpp"

namespace ilosa::test {

class TeacherOverTopics {
 public:
  TeacherOverTopics(ros::NodeHandle& node, const tasks::Task& task,
                    const tasks::TeacherProfile& profile, std::uint64_t seed);

  /// Waits for the first pose (and progress) or `timeout_s`; true when both came.
  bool wait_ready(double timeout_s);
  /// Starts a demonstration (the command `demonstrate` on the node's command topic), drags
  /// demonstration `index` from the moment the node's status says "demonstrate" until the hand is
  /// finished, then lets go and sends `stop` in the same period, as the person with the robot and
  /// the in-process protocol do. False if the node was not out of "demonstrate" again within
  /// `wall_limit_s` of wall-clock time (the hand then lets go).
  bool demonstrate(int index, double wall_limit_s);
  /// Arms the teacher for the next run: it starts when the node's status turns to "run" and
  /// lasts `duration_s` of robot time; `correct` false only watches. Call before `ros-ctl run`.
  void expect_run(double duration_s, bool correct);
  /// Waits until the armed run is over and a task progress from its end has arrived; false after
  /// `wall_limit_s` (the teacher then lets go of the device).
  bool wait_run(double wall_limit_s);
  control::RobotState state();
  tasks::TaskProgress progress();
  std::optional<std::string> status();
  /// Where the teacher pressed the goal button (the TCP it saw at each press), over all runs.
  std::vector<Eigen::Vector3d> goal_labels();

 private:
  enum class Mode { kIdle, kDemonstrate, kRun };
  void on_pose(const geometry_msgs::PoseStamped& msg);
  void on_progress(const std_msgs::String& msg);
  void on_status(const std_msgs::String& msg);
  // One policy period of the teacher, under the mutex.
  void hand_period();
  void run_period();
  void let_go();
  void send_command(const std::string& command);

  const tasks::Task& task_;
  tasks::TeacherProfile profile_;
  std::uint64_t seed_;
  tasks::ScriptedTeacher teacher_;
  ros::Subscriber pose_sub_, progress_sub_, status_sub_;
  ros::Publisher hand_pub_, offset_pub_, joy_pub_, command_pub_;
  std::mutex mutex_;
  control::RobotState state_;  // time_s: the pose's stamp (the robot's clock)
  bool have_state_ = false;
  std::optional<tasks::TaskProgress> progress_;
  double progress_stamp_s_ = -1.0;
  std::optional<std::string> status_;
  std::string phase_;

  Mode mode_ = Mode::kIdle;
  double next_period_s_ = 0.0;                      // robot time of the next policy period
  std::unique_ptr<tasks::DemonstrationHand> hand_;  // from the status "demonstrate" on
  int demonstration_index_ = 0;
  bool demonstration_done_ = false;
  // The armed run.
  double run_duration_s_ = 0.0;
  bool run_correct_ = false;
  bool run_started_ = false;
  double run_end_s_ = 0.0;
  bool run_done_ = false;
  Eigen::Vector3d u_sent_ = Eigen::Vector3d::Zero();
  bool button_down_ = false;
  std::vector<Eigen::Vector3d> goal_labels_m_;
};

}  // namespace ilosa::test
