#pragma once
// The scripted teacher as a ROS node: it sees the robot only through /cartesian_pose (velocity by
// differences of the poses) and the simulated task's /ilosa/sim/progress, drags the compliant arm
// by publishing its hand on /ilosa/hand_wrench (tasks::DemonstrationHand, on every pose: 1 kHz)
// and corrects a run through /spacenav/offset and the goal button on /spacenav/joy (100 Hz).
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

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
  /// Drags demonstration `index` until the hand is finished (blocking, in real time).
  void demonstrate(int index);
  /// Corrects a run for `duration_s` (blocking); `correct` false only watches.
  void correct(double duration_s, bool correct);
  control::RobotState state();
  tasks::TaskProgress progress();
  std::optional<std::string> status();

 private:
  void on_pose(const geometry_msgs::PoseStamped& msg);
  void on_progress(const std_msgs::String& msg);
  void on_status(const std_msgs::String& msg);

  const tasks::Task& task_;
  tasks::TeacherProfile profile_;
  std::uint64_t seed_;
  tasks::ScriptedTeacher teacher_;
  ros::Subscriber pose_sub_, progress_sub_, status_sub_;
  ros::Publisher hand_pub_, offset_pub_, joy_pub_;
  std::mutex mutex_;
  control::RobotState state_;
  bool have_state_ = false;
  double last_pose_s_ = 0.0;
  std::optional<tasks::TaskProgress> progress_;
  std::optional<std::string> status_;
  std::shared_ptr<tasks::DemonstrationHand> hand_;  // while demonstrating
};

}  // namespace ilosa::test
