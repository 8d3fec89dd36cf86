#pragma once
// The Panda's reflexes: the limits the real robot watches below any controller, and what it
// does when one is broken (docs/control.md, "Limits and reflexes"). libfranka aborts the motion
// with a ControlException and the arm stops and holds on its brakes until an error recovery;
// the simulated arm does the same (SimbodyPanda::reflex(); set_joint_state is the recovery).
//
// Watched every 1 ms control tick, as the robot's errors are: joint position, joint velocity,
// commanded torque and torque rate, the TCP's translational and rotational speed, and the
// collision reflexes (the external joint torques or the external wrench at the TCP above the
// collision thresholds that `setCollisionBehavior` configures on the robot). The
// acceleration and jerk limits of docs/reference/panda.md bind the robot's motion generators
// (commanded trajectories); under torque control, which is what the impedance controller is, the
// arm may accelerate as far as its torques allow, so they are not watched here.
#include <optional>
#include <string>

#include "control/panda_parameters.hpp"
#include "control/robot.hpp"

namespace ilosa::control {

enum class ReflexMode {
  kFranka,  ///< the real robot's limits abort the motion and brake the arm (the default)
  kOff,     ///< nothing is watched: for studies of what the arm does without the reflex
};

/// "franka" or "off" (throws ilosa::InvalidInput naming `field` and the value otherwise).
ReflexMode parse_reflex_mode(const std::string& text, const std::string& field);
const char* reflex_mode_name(ReflexMode mode);

/// The first broken limit, as the robot reports it.
struct Reflex {
  /// joint_position, joint_velocity, joint_torque, joint_torque_rate,
  /// cartesian_translation_velocity, cartesian_rotation_velocity, joint_reflex (an external
  /// joint torque past its collision threshold), cartesian_reflex (an external force or moment
  /// at the TCP past its threshold; `joint` is then the axis 1..6 of [Fx Fy Fz Mx My Mz]).
  std::string limit;
  int joint = 0;             ///< 1..7 for a joint limit, 0 for a Cartesian one (1..6: see above)
  double at_s = 0.0;         ///< robot time of the tick that broke it
  double limit_value = 0.0;  ///< the limit (rad, rad/s, Nm, Nm/s, m/s, N)
  double value = 0.0;        ///< what was measured (signed for joints)
};

/// The Cartesian speed limits of the TCP (docs/reference/panda.md).
struct CartesianLimits {
  double translation_m_per_s = 1.7;
  double rotation_rad_per_s = 2.5;
};

/// The upper collision thresholds of the robot's collision behaviour: an external joint torque
/// (Nm) or an external force (N) / moment (Nm) at the TCP above them stops the arm. They are a
/// lab's configuration, not a constant of the robot: Franka's defaults (20 N) stop the contact
/// tasks, and the ILoSA authors' controller package (franka_human_friendly_controllers' README)
/// raises every threshold to 50, the default here.
struct CollisionThresholds {
  Vector7d joint_torque_nm = Vector7d::Constant(50.0);
  Vector6d cartesian_wrench = Vector6d::Constant(50.0);  ///< [Fx Fy Fz (N); Mx My Mz (Nm)]
  void validate() const;
};

/// Checks one tick's state and commanded torques (τ_d exclusive of gravity, τ total) against
/// the limits; `tau_d_previous_nm` is the previous tick's τ_d. Returns the first violation in
/// the order of the list above, or nothing.
std::optional<Reflex> check_reflex_limits(const PandaParameters& params,
                                          const CartesianLimits& cartesian,
                                          const CollisionThresholds& collision,
                                          const RobotState& state,
                                          const Vector7d& tau_d_previous_nm, double period_s);

}  // namespace ilosa::control
