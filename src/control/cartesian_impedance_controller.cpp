#include "control/cartesian_impedance_controller.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::control {

void CartesianImpedanceOptions::validate() const {
  require(damping_ratio > 0.0 && std::isfinite(damping_ratio),
          "impedance options: damping_ratio must be > 0, got ", damping_ratio);
  require(inertia_regularisation >= 0.0,
          "impedance options: inertia_regularisation must be >= 0, got ", inertia_regularisation);
  require(max_position_error_m > 0.0, "impedance options: max_position_error_m must be > 0, got ",
          max_position_error_m);
  require(max_orientation_error_rad > 0.0,
          "impedance options: max_orientation_error_rad must be > 0, got ",
          max_orientation_error_rad);
  require(stiffness_filter > 0.0 && stiffness_filter <= 1.0,
          "impedance options: stiffness_filter must be in (0, 1], got ", stiffness_filter);
  require(pseudo_inverse_damping >= 0.0,
          "impedance options: pseudo_inverse_damping must be >= 0, got ", pseudo_inverse_damping);
  require(control_period_s > 0.0, "impedance options: control_period_s must be > 0, got ",
          control_period_s);
  require((tau_max_nm.array() > 0.0).all(), "impedance options: tau_max_nm must be > 0");
  require((tau_rate_max_nm_per_s.array() > 0.0).all(),
          "impedance options: tau_rate_max_nm_per_s must be > 0");
  require(limit_margin_rad >= 0.0 && limit_stiffness_nm_per_rad >= 0.0,
          "impedance options: limit_margin_rad and limit_stiffness_nm_per_rad must be >= 0, got ",
          limit_margin_rad, " and ", limit_stiffness_nm_per_rad);
  require((q_min_rad.array() < q_max_rad.array()).all(),
          "impedance options: q_min_rad must be below q_max_rad");
}

const char* to_string(ControllerStatus status) {
  switch (status) {
    case ControllerStatus::kOk:
      return "ok";
    case ControllerStatus::kNonFiniteInput:
      return "non-finite state or model: previous torque held";
  }
  return "unknown";
}

Eigen::Vector3d orientation_error(const Eigen::Quaterniond& Q_WE, const Eigen::Quaterniond& Q_WD) {
  Eigen::Quaterniond Q = Q_WE;
  if (Q_WD.coeffs().dot(Q.coeffs()) < 0.0) Q.coeffs() = -Q.coeffs();
  const Eigen::Quaterniond Q_err = Q.inverse() * Q_WD;
  return -(Q.toRotationMatrix() * Q_err.vec());
}

Eigen::Matrix<double, 6, kNumJoints> damped_pinv_of_transpose(const Jacobian& J, double lambda) {
  Matrix6d A = J * J.transpose();
  A.diagonal().array() += lambda * lambda;
  return A.ldlt().solve(J);
}

CartesianImpedanceController::CartesianImpedanceController(const CartesianImpedanceOptions& options)
    : options_(options) {
  options_.validate();
  reset(command_);
}

void CartesianImpedanceController::reset(const ImpedanceCommand& command,
                                         const Vector7d& tau_d_prev) {
  validate(command, options_.stiffness_bounds);
  command_ = normalised(command);
  K_filtered_ = mode_ == ControlMode::kKinesthetic ? Vector6d::Zero() : command_.stiffness;
  k_ns_filtered_ = mode_ == ControlMode::kKinesthetic ? 0.0 : command_.k_ns_nm_per_rad;
  tau_d_prev_ = tau_d_prev;
  output_ = ControllerOutput{};
  output_.tau_d_nm = tau_d_prev;
}

void CartesianImpedanceController::set_command(const ImpedanceCommand& command) {
  validate(command, options_.stiffness_bounds);
  command_ = normalised(command);
}

Matrix6d CartesianImpedanceController::damping_matrix(const RobotModel& model,
                                                      const Vector6d& K) const {
  const double zeta = options_.damping_ratio;
  if (options_.damping == DampingMode::kUnitMass) {
    return (2.0 * zeta * K.array().sqrt()).matrix().asDiagonal();
  }
  // Λ = (J M⁻¹ Jᵀ + εI)⁻¹ = L Lᵀ; with L⁻¹ K L⁻ᵀ = V S Vᵀ, D = 2ζ L V √S Vᵀ Lᵀ makes every
  // mode of Λ ẍ + D ẋ + K x = 0 critically damped.
  const Jacobian& J = model.J_WE();
  const Eigen::LLT<Matrix7d> M_llt(model.mass_matrix());
  const Eigen::Matrix<double, kNumJoints, 6> Minv_Jt = M_llt.solve(J.transpose());
  Matrix6d A = J * Minv_Jt;
  A.diagonal().array() += options_.inertia_regularisation;
  const Matrix6d Lambda = A.inverse();
  const Eigen::LLT<Matrix6d> L_llt(Lambda);
  const Matrix6d L = L_llt.matrixL();
  const Matrix6d Linv = L.triangularView<Eigen::Lower>().solve(Matrix6d::Identity());
  const Matrix6d K_tilde = Linv * K.asDiagonal() * Linv.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(K_tilde);
  const Vector6d sqrt_s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Matrix6d Q = L * eig.eigenvectors();
  return 2.0 * zeta * Q * sqrt_s.asDiagonal() * Q.transpose();
}

const ControllerOutput& CartesianImpedanceController::compute(const RobotModel& model,
                                                              const Vector7d& q,
                                                              const Vector7d& qd) {
  ControllerOutput& out = output_;
  const Jacobian& J = model.J_WE();
  const Eigen::Isometry3d& X_WE = model.X_WE();
  const bool finite =
      q.allFinite() && qd.allFinite() && J.allFinite() && X_WE.matrix().allFinite() &&
      model.coriolis().allFinite() && model.gravity().allFinite() &&
      (options_.damping != DampingMode::kCriticalInertia || model.mass_matrix().allFinite());
  if (!finite) {
    // Nothing sensible can be computed: hold the last torque (bounded by construction).
    out.status = ControllerStatus::kNonFiniteInput;
    out.rate_limited = false;
    out.saturated = false;
    out.tau_d_nm = tau_d_prev_;
    if (!out.tau_gravity_nm.allFinite()) out.tau_gravity_nm.setZero();
    out.tau_total_nm = (out.tau_d_nm + out.tau_gravity_nm)
                           .cwiseMax(-options_.tau_max_nm)
                           .cwiseMin(options_.tau_max_nm);
    return out;
  }
  out.status = ControllerStatus::kOk;

  // Stiffness filter towards the commanded (or, teaching, zero) stiffness.
  const bool teaching = mode_ == ControlMode::kKinesthetic;
  const Vector6d K_target = teaching ? Vector6d::Zero() : command_.stiffness;
  const double k_ns_target = teaching ? 0.0 : command_.k_ns_nm_per_rad;
  const double alpha = options_.stiffness_filter;
  K_filtered_ += alpha * (K_target - K_filtered_);
  k_ns_filtered_ += alpha * (k_ns_target - k_ns_filtered_);
  out.stiffness = K_filtered_;

  // Clipped pose error in W.
  const Eigen::Quaterniond Q_WE(X_WE.linear());
  out.error.head<3>() = X_WE.translation() - command_.p_WD;
  out.error.tail<3>() = orientation_error(Q_WE, command_.Q_WD);
  const Vector6d raw_error = out.error;
  out.error.head<3>() = out.error.head<3>()
                            .cwiseMax(-options_.max_position_error_m)
                            .cwiseMin(options_.max_position_error_m);
  out.error.tail<3>() = out.error.tail<3>()
                            .cwiseMax(-options_.max_orientation_error_rad)
                            .cwiseMin(options_.max_orientation_error_rad);
  out.error_clipped = !(raw_error.array() == out.error.array()).all();

  // Task torque.
  const Vector6d V_WE = J * qd;
  const Matrix6d D = damping_matrix(model, K_filtered_);
  out.F_task_W = -(K_filtered_.asDiagonal() * out.error) - D * V_WE;
  Vector7d tau = J.transpose() * out.F_task_W;

  // Null-space torque through the damped projector.
  if (k_ns_filtered_ > 0.0) {
    const Eigen::Matrix<double, 6, kNumJoints> Jt_pinv =
        damped_pinv_of_transpose(J, options_.pseudo_inverse_damping);
    const Matrix7d N = Matrix7d::Identity() - J.transpose() * Jt_pinv;
    tau += N * (k_ns_filtered_ * (command_.q_ns_rad - q) - 2.0 * std::sqrt(k_ns_filtered_) * qd);
  }
  if (options_.compensate_coriolis) tau += model.coriolis();

  if (options_.repel_joint_limits && options_.limit_stiffness_nm_per_rad > 0.0) {
    const double m = options_.limit_margin_rad;
    const double k = options_.limit_stiffness_nm_per_rad;
    for (int i = 0; i < kNumJoints; ++i) {
      const double below = options_.q_min_rad[i] + m - q[i];
      const double above = q[i] - (options_.q_max_rad[i] - m);
      if (below > 0.0) tau[i] += k * below;
      if (above > 0.0) tau[i] -= k * above;
    }
  }

  // Saturation so that τ_d + g stays within the joint torque limits, then the rate limit.
  const Vector7d g = options_.compensate_gravity ? model.gravity() : Vector7d::Zero();
  const Vector7d tau_sat = tau.cwiseMax(-options_.tau_max_nm - g).cwiseMin(options_.tau_max_nm - g);
  out.saturated = !(tau_sat.array() == tau.array()).all();
  const Vector7d max_step = options_.tau_rate_max_nm_per_s * options_.control_period_s;
  const Vector7d step = (tau_sat - tau_d_prev_).cwiseMax(-max_step).cwiseMin(max_step);
  out.rate_limited = !(step.array() == (tau_sat - tau_d_prev_).array()).all();
  out.tau_d_nm = tau_d_prev_ + step;
  tau_d_prev_ = out.tau_d_nm;

  out.tau_gravity_nm = g;
  const Vector7d total = out.tau_d_nm + g;
  out.tau_total_nm = total.cwiseMax(-options_.tau_max_nm).cwiseMin(options_.tau_max_nm);
  out.saturated = out.saturated || !(out.tau_total_nm.array() == total.array()).all();
  return out;
}

}  // namespace ilosa::control
