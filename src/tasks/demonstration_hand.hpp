#pragma once
// The scripted teacher's hand during a kinesthetic demonstration, one step at a time: the
// person's plan along the intent's path (the hand's target waits while the robot lags, the push
// builds up where the task needs force, the wobble fades near force regions) and the wrench
// their hand and wrist apply at the TCP. ScriptedTeacher::demonstrate runs it on the simulated
// Panda; a teacher that only sees the robot's state from outside (the ROS test node, which
// publishes the wrench as the hand topic) steps it the same way:
//
//   DemonstrationHand hand(task, profile, seed, index, state);   // the robot at the path start
//   while (!hand.finished(state.time_s)) {
//     hand.update(state);                                        // every policy period
//     … for each control tick: apply hand.wrench(state) at the TCP …
//   }
#include <cstdint>
#include <memory>

#include "control/external_forces.hpp"
#include "control/robot.hpp"
#include "tasks/task.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa::tasks {

class DemonstrationHand {
 public:
  /// Demonstration `index` of `task` by a person with `profile` (random stream from `seed`
  /// and the index, as ScriptedTeacher draws it). Throws ilosa::InvalidInput when `start` is
  /// not within 2 cm of the path's start.
  DemonstrationHand(const Task& task, const TeacherProfile& profile, std::uint64_t seed, int index,
                    const control::RobotState& start);
  ~DemonstrationHand();
  DemonstrationHand(const DemonstrationHand&) = delete;
  DemonstrationHand& operator=(const DemonstrationHand&) = delete;

  /// The person's plan after seeing `state` (call once per policy period, `policy_period_s`
  /// apart).
  void update(const control::RobotState& state, double policy_period_s);
  /// Whether the hand is still moving along the path at robot time `time_s` (false once the
  /// path is done or the person gave up on a robot that does not follow).
  bool moving(double time_s) const;
  /// Whether the demonstration is over at `time_s`: moving() ended and, on a single motion, the
  /// hand has held still at the goal for the settling time since.
  bool finished(double time_s);
  /// The wrench [force; moment] (base frame) the hand and the wrist apply at this state.
  control::Vector6d wrench(const control::RobotState& state);
  const TaskIntent& intent() const;
  /// How long the hand holds at the goal after the path on a single motion (s).
  static double hold_s();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ilosa::tasks
