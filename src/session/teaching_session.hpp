#pragma once
// The core of an interactive teaching session (docs/session.md), shared by every front end: the
// browser session of `ilosa teach`, the ROS node, and the headless replay of a recording.
//
//   idle ──demonstrate──> demonstrate ──stop──> idle ──train──> trained ──run──> run ⇄ paused
//     ^                                                            ^   <──stop──┘   (pause)
//     └────────────── reset (robot and scene back) ────────────────┴── undo-last-round
//
// It owns the learner, the robot (when it is in the process), the task's scene (a SessionWorld,
// when simulated) and the event log. Inputs are applied between ticks; every accepted input goes
// into the log with the tick it was applied before, so that replaying the log through a fresh
// session gives the same model bit for bit.
//
// Two ways to step it, one tick (one policy period, 100 Hz) at a time:
//  * in-process robot (the simulated Panda):  session.advance();  // robot.run(one period)
//  * external robot (ROS): the measured state in, the command out, no simulation in the core:
//        TickOutput out = session.step(state);   // then send out.mode / out.command / gripper
//    In this mode the core logs the part of each state it reads (time, q, TCP pose, gripper),
//    so that the replay is exact too.
// Not thread-safe: a front end with several threads serialises every call.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "control/robot.hpp"
#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/learner_config.hpp"
#include "session/event_log.hpp"
#include "session/session_input.hpp"
#include "session/session_world.hpp"

namespace ilosa::session {

enum class Phase { kIdle, kDemonstrate, kTrained, kRun, kPaused };
/// "idle", "demonstrate", "trained", "run", "paused".
const char* phase_name(Phase phase);

/// What the robot is to do for the next policy period.
struct TickOutput {
  control::ControlMode mode = control::ControlMode::kImpedance;
  control::ImpedanceCommand command;
  double gripper_width_m = 0.08;
};

/// Everything a display shows, after the last tick.
struct SessionView {
  Phase phase = Phase::kIdle;
  long tick = 0;
  double time_s = 0.0;             ///< robot time of the last tick
  control::RobotState robot;       ///< the state of the last tick
  TickOutput output;               ///< what was sent to the robot at that tick
  bool has_learner = false;        ///< trained (or loaded)
  learners::Command learner;       ///< the learner's view at the TCP (if has_learner)
  Eigen::Index n_data = 0;         ///< the learner's database size
  int demonstrations = 0;          ///< recorded and kept
  long demonstration_samples = 0;  ///< of the one being recorded
  int rounds = 0;                  ///< runs started from the trained phase
  Eigen::Vector3d hand_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d teleop = Eigen::Vector3d::Zero();
  bool last_tick_feedback = false;  ///< the learner took the last tick's input as feedback
  long model_version = 0;           ///< changes whenever the learner's databases change
  std::string last_input;           ///< a short text of the last accepted input
  std::string notice;               ///< what the session wants the person to know
};

struct SessionOptions {
  learners::LearnerConfig learner;
  /// Policy period (s) when the robot is external; an in-process robot's own period wins.
  double policy_period_s = 0.01;
  /// Kinesthetic recording period (s): 10 Hz, as the paper and the scripted teacher record.
  double recording_period_s = 0.1;
  /// Whether `save` writes files (a replay records saves without writing them again).
  bool write_saves = true;
};

class TeachingSession {
 public:
  /// In-process robot (never null); `world` may be null (then reset only re-holds the pose).
  TeachingSession(SessionOptions options, std::unique_ptr<control::Robot> robot,
                  std::unique_ptr<SessionWorld> world);
  /// External robot: step() only.
  explicit TeachingSession(SessionOptions options);
  ~TeachingSession();
  TeachingSession(const TeachingSession&) = delete;
  TeachingSession& operator=(const TeachingSession&) = delete;

  /// Starts trained from a saved model (before the first tick; logged as the initial model by
  /// the recording, not as an event).
  void load_learner(std::unique_ptr<learners::IlosaLearner> learner);

  /// Validates and applies an input between ticks, and logs it. Throws ilosa::InvalidInput
  /// naming what is wrong (a bad value, or a command the phase does not allow, e.g. `train`
  /// without a demonstration); a refused input changes nothing and is not logged.
  void input(const SessionInput& in);

  /// In-process robot: one policy period (the tick computes the command the robot then runs).
  void advance();
  /// External robot (or the in-process robot's callback): one tick on a measured state.
  TickOutput step(const control::RobotState& state);

  /// Marks the end of the log at the current tick (a replay runs up to it). Idempotent; no
  /// input or tick may follow.
  void finish_log();

  const SessionView& view() const { return view_; }
  Phase phase() const { return view_.phase; }
  long tick() const { return tick_; }
  double policy_period_s() const { return policy_period_s_; }
  const learners::IlosaLearner* learner() const { return learner_.get(); }
  const std::vector<learners::Demonstration>& demonstrations() const { return demonstrations_; }
  const EventLog& log() const { return log_; }
  const SessionOptions& options() const { return options_; }
  /// The in-process robot, or nullptr.
  const control::Robot* robot() const { return robot_.get(); }
  /// The simulated world, or nullptr.
  const SessionWorld* world() const { return world_.get(); }

 private:
  void apply(const SessionInput& in);
  void apply_command(const SessionInput& in);
  void begin_demonstration();
  void end_demonstration();
  void train();
  void set_phase(Phase phase);
  void run_tick(const control::RobotState& state);

  SessionOptions options_;
  std::unique_ptr<control::Robot> robot_;  // before world_: the world refers to it
  std::unique_ptr<SessionWorld> world_;
  double policy_period_s_;
  long recording_decimation_;

  std::unique_ptr<learners::IlosaLearner> learner_;
  learners::Command command_;
  std::vector<learners::Demonstration> demonstrations_;
  std::vector<control::RobotState> recording_;
  long demonstration_start_tick_ = 0;
  std::vector<learners::LearnerState> round_starts_;  // the learner as each run began

  TickOutput output_;
  bool have_first_state_ = false;
  bool hold_pending_ = true;  // the next tick holds the pose it finds
  bool goal_pending_ = false;
  long tick_ = 0;
  EventLog log_;
  SessionView view_;
};

}  // namespace ilosa::session
