#pragma once
// The safety rules between a learner and a robot on a link (docs/ros.md, "Bad messages"):
//  * a state older than `stale_timeout_s` (or none yet) stops the policy: the front end pauses
//    and the last safe command stays in force (the robot holds where it was sent);
//  * a command that fails control::validate (NaN, a stiffness out of bounds, a quaternion that
//    is not unit) is never sent: the last safe command is repeated and the reason logged;
//  * passive (kinesthetic teaching) is a command like any other: zero Cartesian and null-space
//    stiffness at the current pose, as the authors make their controller passive.
#include <optional>
#include <string>

#include "control/impedance_command.hpp"
#include "control/robot.hpp"
#include "transport/robot_link.hpp"

namespace ilosa::transport {

struct GuardOptions {
  /// A robot state older than this stops the policy (s). The controller publishes at 1 kHz; 0.1 s
  /// is ten learner periods at 100 Hz.
  double stale_timeout_s = 0.1;
  control::StiffnessBounds bounds;
  /// Throws ilosa::InvalidInput naming the field.
  void validate() const;
};

enum class StateHealth { kNone, kFresh, kStale };
const char* to_string(StateHealth health);

class CommandGuard {
 public:
  explicit CommandGuard(const GuardOptions& options = {});

  /// Whether the state can drive the policy at `now_s` (same clock as received_s).
  StateHealth check_state(const std::optional<RobotSample>& sample, double now_s) const;

  /// The command to send: `proposed` (normalised) when it validates, else the last safe one,
  /// with the reason in `rejected` (empty when accepted). nullopt when nothing safe was ever
  /// proposed (then nothing may be sent).
  std::optional<control::ImpedanceCommand> filter(const control::ImpedanceCommand& proposed,
                                                  std::string& rejected);
  const std::optional<control::ImpedanceCommand>& last_safe() const { return last_safe_; }
  const GuardOptions& options() const { return options_; }

 private:
  GuardOptions options_;
  std::optional<control::ImpedanceCommand> last_safe_;
};

/// Zero Cartesian and null-space stiffness with the attractor at the measured pose: the
/// controller only compensates gravity, so a person can guide the arm.
control::ImpedanceCommand passive_command(const control::RobotState& at);
/// The default stiffness with the attractor at the measured pose: the arm holds still.
control::ImpedanceCommand hold_command(const control::RobotState& at);

}  // namespace ilosa::transport
