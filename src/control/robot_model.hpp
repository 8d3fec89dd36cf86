#pragma once
// The model quantities a Cartesian impedance controller needs, for one robot at one (q, q̇).
// Implemented by PandaModel (plain Eigen, the nominal robot, as libfranka's model is on the real
// arm) and by the Simbody model inside SimbodyPanda (whatever the simulated scene holds).
#include "control/types.hpp"

namespace ilosa::control {

class RobotModel {
 public:
  virtual ~RobotModel() = default;
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  /// Evaluates the model at joint positions q (rad) and velocities q̇ (rad/s); every accessor
  /// below refers to this point until the next call.
  virtual void update(const Vector7d& q, const Vector7d& qd) = 0;

  /// Pose of the tool centre point E in the base frame W.
  virtual const Eigen::Isometry3d& X_WE() const = 0;
  /// Geometric Jacobian of E in W, rows [v; ω]: V_WE = J_WE q̇.
  virtual const Jacobian& J_WE() const = 0;
  /// Joint-space mass matrix M(q) (kg·m²), symmetric positive definite.
  virtual const Matrix7d& mass_matrix() const = 0;
  /// Coriolis and centrifugal torques C(q, q̇) q̇ (Nm).
  virtual const Vector7d& coriolis() const = 0;
  /// Gravity torques g(q) (Nm): the joint torques that hold the arm still against gravity.
  virtual const Vector7d& gravity() const = 0;

 protected:
  RobotModel() = default;
};

}  // namespace ilosa::control
