#pragma once
// The boundary every robot sits behind: the simulated Panda now (SimbodyPanda), a real arm later.
// State comes out, impedance commands go in; time advances through run(), which calls a policy
// at the policy rate (100 Hz) while the controller runs at the control rate (1 kHz).
// Names (p_WE_m, Q_WE, V_WE, F_ext_hat_WE), frames and units: docs/notation.md.
#include <functional>

#include "control/impedance_command.hpp"
#include "control/types.hpp"

namespace ilosa::control {

/// What the robot measures, all in the base frame W and SI units.
struct RobotState {
  double time_s = 0.0;
  Vector7d q_rad = Vector7d::Zero();
  Vector7d qd_rad_per_s = Vector7d::Zero();
  Eigen::Vector3d p_WE_m = Eigen::Vector3d::Zero();          ///< TCP position
  Eigen::Quaterniond Q_WE = Eigen::Quaterniond::Identity();  ///< TCP orientation
  Vector6d V_WE = Vector6d::Zero();                          ///< TCP velocity [v (m/s); ω (rad/s)]
  /// Wrench the environment applies at the TCP, [force (N); moment (Nm)] in W, when the robot can
  /// tell (the real Panda estimates it; the simulation reports the external forces it applies).
  bool has_external_wrench = false;
  Vector6d F_ext_WE = Vector6d::Zero();
  /// External torques at the joints: what the table, the scene and the TCP wrench apply to the
  /// arm (the real robot estimates them as `tau_ext_hat_filtered`; the simulation knows them),
  /// and their wrench at the TCP, J_WEᵀ⁺ τ_ext (damped least squares), [force (N); moment (Nm)] in
  /// W (`O_F_ext_hat_K`). Its collision reflex watches both (reflexes.hpp).
  Vector7d tau_ext_nm = Vector7d::Zero();
  Vector6d F_ext_hat_WE = Vector6d::Zero();
  Vector7d tau_J_d_nm = Vector7d::Zero();  ///< commanded torque, exclusive of gravity
  Vector7d tau_J_nm = Vector7d::Zero();    ///< total torque acting at the joints
  double gripper_width_m = 0.0;
};

enum class ControlMode {
  kImpedance,    ///< the Cartesian impedance law with the commanded attractor and stiffness
  kKinesthetic,  ///< gravity compensation, zero Cartesian and null-space stiffness (teaching)
};

class Robot;
/// Called at the policy rate with the current state; may call robot.set_command() and friends.
using PolicyCallback = std::function<void(const RobotState& state, Robot& robot)>;

class Robot {
 public:
  virtual ~Robot() = default;
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  virtual const RobotState& state() const = 0;
  /// Validates (throws ilosa::InvalidInput naming the field) and takes the command; a rejected
  /// command leaves the previous one in force.
  virtual void set_command(const ImpedanceCommand& command) = 0;
  virtual const ImpedanceCommand& command() const = 0;
  virtual void set_mode(ControlMode mode) = 0;
  virtual ControlMode mode() const = 0;
  /// Gripper opening between the fingers (m), within [0, 0.08].
  virtual void set_gripper_width(double width_m) = 0;
  /// Advances the robot by `duration_s` (rounded to whole control periods), calling `policy`
  /// before every policy period when given.
  virtual void run(double duration_s, const PolicyCallback& policy = nullptr) = 0;
  virtual double control_period_s() const = 0;
  virtual double policy_period_s() const = 0;

 protected:
  Robot() = default;
};

}  // namespace ilosa::control
