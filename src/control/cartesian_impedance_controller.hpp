#pragma once
// The Cartesian impedance law of franka_ros's example controller and of TU Delft's variable
// impedance controller (the one the ILoSA authors run), in plain Eigen (docs/control.md):
//
//   e      = clip([p − p_d ; e_R])          e_R = −R_WE vec(Q_WE⁻¹ Q_WD)   (base frame W)
//   F      = −K e − D V_WE                  K diagonal, filtered: K ← K + α (K_cmd − K) per tick
//   τ_task = J_WEᵀ F
//   τ_ns   = (I − Jᵀ J^{T+}) (k_ns (q_ns − q) − 2√k_ns q̇)   J^{T+} damped pseudo-inverse, λ = 0.2
//   τ_d    = τ_task + τ_ns + C(q, q̇) q̇ + τ_limits        τ_limits repels joints from their stops
//   τ_d    ← clamp(τ_d, −τ_max − g, τ_max − g)             (torque saturation with gravity)
//   τ_d    ← τ_prev + clamp(τ_d − τ_prev, ±τ̇_max Δt)       (1 Nm per 1 ms tick)
//   τ      = τ_d + g(q)                                   (the real arm adds g itself)
//
// Damping: D = diag(2ζ√K_i) (the reference controllers, "unit-mass" damping) or D critical
// with respect to the Cartesian inertia Λ(q) = (J M⁻¹ Jᵀ)⁻¹ by double diagonalisation.
//
//   CartesianImpedanceController controller;
//   controller.reset(command);
//   model.update(q, qd);
//   const ControllerOutput& out = controller.compute(model, q, qd);   // out.tau_total_nm
#include <string>

#include "control/impedance_command.hpp"
#include "control/panda_parameters.hpp"
#include "control/robot.hpp"
#include "control/robot_model.hpp"

namespace ilosa::control {

enum class DampingMode {
  kUnitMass,         ///< D = diag(2ζ√K_i), as franka_ros and the TU Delft controller do
  kCriticalInertia,  ///< D critical with respect to Λ(q) (Albu-Schäffer et al., ICRA 2003)
};

struct CartesianImpedanceOptions {
  /// Damping design; the experiments use kUnitMass, the law of the real ILoSA controller.
  DampingMode damping = DampingMode::kUnitMass;
  /// Damping ratio ζ applied in both modes (1 = the reference controllers).
  double damping_ratio = 1.0;
  /// Regularisation added to J M⁻¹ Jᵀ before inverting it for Λ (kCriticalInertia only).
  double inertia_regularisation = 1e-4;
  /// Attractor-error clipping per axis (TU Delft controller): position (m), orientation (rad).
  double max_position_error_m = 0.05;
  double max_orientation_error_rad = 0.15;
  /// Stiffness filter gain per control tick, K ← K + α (K_cmd − K); 1 means no filtering.
  double stiffness_filter = 0.02;
  /// Damping λ of the pseudo-inverse J^{T+} = (J Jᵀ + λ² I)⁻¹ J in the null-space projector.
  double pseudo_inverse_damping = 0.2;
  /// Control period (s); the torque-rate limit per tick is tau_rate_max · period.
  double control_period_s = 0.001;
  /// Joint torque and torque-rate limits (Nm, Nm/s); Panda values by default.
  Vector7d tau_max_nm = panda_parameters().tau_max_nm;
  Vector7d tau_rate_max_nm_per_s = panda_parameters().tau_rate_max_nm_per_s;
  /// Add C(q, q̇) q̇ (the reference controllers do).
  bool compensate_coriolis = true;
  /// Add g(q) to the output torque: true in simulation, false on a real arm that adds it itself.
  bool compensate_gravity = true;
  /// Joint-limit repulsion: within `limit_margin_rad` of a stop, a spring of
  /// `limit_stiffness_nm_per_rad` pushes the joint back (TU Delft controller).
  bool repel_joint_limits = true;
  double limit_margin_rad = 0.1;
  double limit_stiffness_nm_per_rad = 20.0;
  Vector7d q_min_rad = panda_parameters().q_min_rad;
  Vector7d q_max_rad = panda_parameters().q_max_rad;
  /// Safety bounds on commanded stiffness.
  StiffnessBounds stiffness_bounds;

  /// Throws ilosa::InvalidInput naming the field and value that break a rule.
  void validate() const;
};

enum class ControllerStatus {
  kOk,
  kNonFiniteInput,  ///< the state or the model was not finite: the previous torque was held
};
const char* to_string(ControllerStatus status);

struct ControllerOutput {
  Vector7d tau_d_nm = Vector7d::Zero();        ///< torque exclusive of gravity (to a real arm)
  Vector7d tau_gravity_nm = Vector7d::Zero();  ///< g(q), added when compensate_gravity
  Vector7d tau_total_nm = Vector7d::Zero();    ///< what acts on the joints, saturated
  Vector6d error = Vector6d::Zero();           ///< clipped pose error [m; rad]
  Vector6d F_task_W = Vector6d::Zero();        ///< Cartesian wrench −K e − D V
  Vector6d stiffness = Vector6d::Zero();       ///< filtered diagonal stiffness in force
  bool error_clipped = false;                  ///< the attractor was farther than the clip
  bool rate_limited = false;                   ///< the torque-rate limit was active this tick
  bool saturated = false;                      ///< the torque limit was active this tick
  ControllerStatus status = ControllerStatus::kOk;
};

class CartesianImpedanceController {
 public:
  explicit CartesianImpedanceController(const CartesianImpedanceOptions& options = {});

  /// Takes `command` (validated; the filtered stiffness starts at its stiffness) and sets the
  /// previous torque for the rate limit.
  void reset(const ImpedanceCommand& command, const Vector7d& tau_d_prev = Vector7d::Zero());
  /// Validates (throws ilosa::InvalidInput) and takes a new target command.
  void set_command(const ImpedanceCommand& command);
  const ImpedanceCommand& command() const { return command_; }
  void set_mode(ControlMode mode) { mode_ = mode; }
  ControlMode mode() const { return mode_; }

  /// One control tick. `model` must have been updated at (q, qd).
  const ControllerOutput& compute(const RobotModel& model, const Vector7d& q, const Vector7d& qd);
  const ControllerOutput& output() const { return output_; }
  const CartesianImpedanceOptions& options() const { return options_; }

  /// The damping matrix D for stiffness K (diagonal) at the model's current point.
  Matrix6d damping_matrix(const RobotModel& model, const Vector6d& K) const;

 private:
  CartesianImpedanceOptions options_;
  ImpedanceCommand command_;
  ControlMode mode_ = ControlMode::kImpedance;
  Vector6d K_filtered_ = Vector6d::Zero();
  double k_ns_filtered_ = 0.0;
  Vector7d tau_d_prev_ = Vector7d::Zero();
  ControllerOutput output_;
};

/// Orientation error e_R = −R_WE vec(Q_WE⁻¹ Q_WD), sign-aligned quaternions (franka_ros); for a
/// small rotation θ about axis a from D to E it is ≈ (θ/2) a.
Eigen::Vector3d orientation_error(const Eigen::Quaterniond& Q_WE, const Eigen::Quaterniond& Q_WD);

/// Damped pseudo-inverse of Jᵀ: (J Jᵀ + λ² I)⁻¹ J, as franka_ros's pseudoInverse with damping λ.
Eigen::Matrix<double, 6, kNumJoints> damped_pinv_of_transpose(const Jacobian& J, double lambda);

}  // namespace ilosa::control
