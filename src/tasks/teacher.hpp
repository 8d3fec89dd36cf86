#pragma once
// The scripted teacher: a seeded stand-in for the person of the ILoSA experiments. It knows the
// task's intent (TaskIntent) and acts only through what a person has: a hand that drags the
// compliant robot (kinesthetic demonstration, recorded at 10 Hz) and a SpaceNavigator-like 3-D
// input u ∈ [−1, 1]³ with a goal button, subject to its profile's reaction delay, noise,
// dead-band and patience. Deterministic: the same task, profile and seed give the same
// recordings and inputs.
//
//   ScriptedTeacher teacher(*task, teacher_profile("expert"), seed);
//   task->reset(robot);
//   DemonstrationRecording demo = teacher.demonstrate(robot, 0);
//   task->reset(robot);
//   teacher.begin_episode();
//   robot.run(T, [&](const RobotState& s, Robot&) {
//     task->observe(s, robot);
//     TeleopInput in = teacher.feedback(s, task->progress());   // every policy tick
//     … learner.correct(s.p_WE_m, in.u, in.goal_pressed) …
//   });
#include <cstdint>
#include <deque>

#include <Eigen/Core>

#include "control/robot.hpp"
#include "control/simbody_panda.hpp"
#include "tasks/seeded_random.hpp"
#include "tasks/task.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa::tasks {

/// A kinesthetic demonstration as the robot recorded it, at 10 Hz from its start (the layout of
/// learners::Demonstration, which the runner converts it to).
struct DemonstrationRecording {
  Eigen::VectorXd time_s;           ///< T, from 0
  Eigen::MatrixXd positions_m;      ///< T × 3, TCP in W
  Eigen::MatrixXd orientations;     ///< T × 4, TCP quaternion (w, x, y, z)
  Eigen::VectorXd gripper_width_m;  ///< T
  Eigen::MatrixXd joints_rad;       ///< T × 7
  double duration_s() const { return time_s.size() > 0 ? time_s(time_s.size() - 1) : 0.0; }
};

/// One reading of the input device.
struct TeleopInput {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  ///< in [−1, 1]³, zero inside the dead-band
  bool goal_pressed = false;
  bool active() const { return goal_pressed || !u.isZero(); }
};

class ScriptedTeacher {
 public:
  static constexpr double kRecordingPeriodS = 0.1;  ///< 10 Hz, as the paper records

  /// Keeps a reference to the task (it must outlive the teacher); validates the profile.
  ScriptedTeacher(const Task& task, TeacherProfile profile, std::uint64_t seed);
  ScriptedTeacher(const ScriptedTeacher&) = delete;
  ScriptedTeacher& operator=(const ScriptedTeacher&) = delete;

  /// Kinesthetic demonstration `index` along the task's intent(index): the robot in
  /// ControlMode::kKinesthetic, the TCP dragged by a control::TeacherHand towards a target moving
  /// along the path (plus the person's wobble, which fades out within 3 cm of a force region:
  /// care where it matters), the orientation held by the hand, recorded at 10 Hz until the path
  /// ends and the hand has settled (1 s). The target waits while the TCP lags it by more than
  /// 5 cm; inside a force region the hand's extra push along it builds up at 40 N/s while the
  /// robot does not give, up to 1.25 × the stated force (a stuck plug is pulled until it gives,
  /// a free one is not rammed); after max(3 T, T + 10 s) the person gives up. Call
  /// task.reset(robot) first (the robot must be within 2 cm of the path's start, else
  /// ilosa::InvalidInput). It clears the robot's TCP wrench sources at the end and leaves the
  /// robot in impedance mode holding its final pose. `observer`, when given, is called every
  /// policy tick before the teacher acts (the runner calls task.observe() and logs there; it must
  /// not change the command).
  DemonstrationRecording demonstrate(control::SimbodyPanda& robot, int index,
                                     const control::PolicyCallback& observer = nullptr);

  /// Starts a corrective episode: empties the delay line and the stall timer, progress along
  /// the intended path back to its start (the random stream goes on).
  void begin_episode();
  /// The input at this policy tick (call it every tick with increasing time). The person sees
  /// the state now and acts reaction_delay_s later: a deviation from the intended path beyond
  /// max(the profile's tolerance, the task's goal tolerance) that has lasted patience_s is
  /// corrected by a 50 ms tap (u = gain · deviation of the anticipated position), then watched;
  /// a robot stalled away from the goal for longer than patience_s is pushed along the intended
  /// direction (inside a force region along the motion, along the force the task needs: the plug
  /// that does not come out is pulled), the push building up over 1 s; where the task needs
  /// force across the motion (pressing on a board) and the robot applies less than half of it
  /// (from progress.contact_force_W_n) for longer than patience_s, the person presses along it,
  /// building up likewise; noise is added while acting, then the dead-band. The goal button is
  /// pressed once when the robot arrives at rest within half the goal tolerance, and again only
  /// after the robot has left that region and arrived again.
  TeleopInput feedback(const control::RobotState& state, const TaskProgress& progress);

  const TeacherProfile& profile() const { return profile_; }
  std::uint64_t seed() const { return seed_; }

 private:
  struct Pending {
    double act_time_s;
    TeleopInput input;
  };
  TeleopInput perceive(const control::RobotState& state, const TaskProgress& progress);
  /// The point of the intended path closest to p: over the whole path for a single motion,
  /// around the progress so far for a periodic one (its loops overlap in space).
  PathPoint closest_on_path(const Eigen::Vector3d& p) const;
  /// Whether p is at the path's end (on a periodic path, in its last loop).
  bool at_path_end(const Eigen::Vector3d& p) const;
  /// Sets u to the correction tap of a lasting deviation (move and wait) and says whether one is
  /// given now.
  bool deviation_tap(const control::RobotState& state, Eigen::Vector3d& u);
  /// Adds the push on a robot stalled before the end, built up after the person's patience.
  void add_stall_push(const control::RobotState& state, const PathPoint& closest, bool finished,
                      Eigen::Vector3d& u);
  /// Adds the push along a force region pressed too lightly, built up after patience.
  void add_press_push(const control::RobotState& state, const TaskProgress& progress,
                      const PathPoint& closest, bool finished, Eigen::Vector3d& u);
  /// Motor noise on an input given, then the knob's travel and the dead band.
  void add_motor_noise(Eigen::Vector3d& u);

  const Task& task_;
  TeacherProfile profile_;
  std::uint64_t seed_;
  TaskIntent intent_;  // intent(0): the path corrections refer to
  SeededRandom random_;
  std::deque<Pending> pending_;
  TeleopInput current_;
  double path_time_s_ = 0.0;
  double stall_since_s_ = -1.0;
  double light_since_s_ = -1.0;
  bool goal_labelled_on_this_arrival_ = false;       // until the robot leaves the goal region
  Eigen::Vector3d tap_u_ = Eigen::Vector3d::Zero();  // the deviation tap being given
  double tap_until_s_ = -1.0;                        // the tap is held until then
  double watch_until_s_ = -1.0;                      // no new tap before then
  double deviated_since_s_ = -1.0;                   // off the path since then
};

}  // namespace ilosa::tasks
