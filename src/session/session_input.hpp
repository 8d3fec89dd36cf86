#pragma once
// The inputs of a teaching session, as every front end (the browser page, the ROS node, a
// replayed event log) hands them to the core: the person's hand on the TCP, the 3-D mouse, the
// goal button, the gripper, and the session commands. Names are the contract of the HTTP API
// and of the event log (docs/session.md).
#include <string>

#include <Eigen/Core>

namespace ilosa::session {

enum class InputKind {
  kHandForce,  ///< force (N, base frame) of the person's hand on the TCP, held until replaced
  kTeleop,     ///< 3-D mouse deflection u ∈ [−1, 1]³, held until replaced
  kGoal,       ///< the goal button: labels the TCP position at the next tick of a run
  kGripper,    ///< gripper opening (m), within [0, 0.08]
  kCommand,    ///< one of the session commands below
};

enum class SessionCommand {
  kDemonstrate,    ///< start a kinesthetic demonstration (the arm goes compliant)
  kStop,           ///< end the demonstration, or the run
  kTrain,          ///< train the learner on every demonstration recorded so far
  kRun,            ///< the policy drives the robot; teleoperation corrects it
  kPause,          ///< hold the current pose (toggles: a second pause resumes the run)
  kReset,          ///< robot and scene back to the start
  kSave,           ///< write the model (atomically) to the input's path
  kUndoLastRound,  ///< the learner as it was when the last run began
};

/// "demonstrate", "stop", "train", "run", "pause", "reset", "save", "undo-last-round".
const char* command_name(SessionCommand command);
/// Throws ilosa::InvalidInput naming `field` and the value for an unknown name.
SessionCommand parse_command(const std::string& name, const std::string& field = "command");
const char* input_kind_name(InputKind kind);
/// Throws ilosa::InvalidInput naming `field` and the value for an unknown name.
InputKind parse_input_kind(const std::string& name, const std::string& field = "event");

struct SessionInput {
  InputKind kind = InputKind::kCommand;
  /// Hand force (N), teleop u, or gripper width in x (m); unused otherwise.
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  SessionCommand command = SessionCommand::kStop;
  std::string path;  ///< kSave: where the model goes

  static SessionInput hand_force(const Eigen::Vector3d& force_n);
  static SessionInput teleop(const Eigen::Vector3d& u);
  static SessionInput goal();
  static SessionInput gripper(double width_m);
  static SessionInput make_command(SessionCommand command, std::string path = {});

  /// Throws ilosa::InvalidInput naming the field and the value: a non-finite number, a teleop
  /// component outside [−1, 1], a hand force above kMaxHandForceN, a gripper width outside
  /// [0, 0.08], a save without a path or with a path that is not printable.
  void validate() const;
};

/// Throws ilosa::InvalidInput naming `field` if `path` holds a control character (a line break,
/// a tab, a NUL): the event log could not read such a path back, and the file system would cut
/// it at a NUL and write another file than the one named.
void require_printable_path(const std::string& path, const std::string& field);

/// The strongest pull a person's hand gives in the session (N); a larger one is refused.
inline constexpr double kMaxHandForceN = 100.0;
inline constexpr double kMaxGripperWidthM = 0.08;

}  // namespace ilosa::session
