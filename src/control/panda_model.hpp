#pragma once
// Rigid-body model of the nominal Panda (links 1..7, hand and TCP; panda_parameters.hpp) in plain
// Eigen: forward kinematics, the TCP Jacobian, the mass matrix, Coriolis and gravity torques for
// any q. It is what the controller uses on the simulated arm (libfranka gives the same quantities
// on the real one), and the joint-space helper for tests, tasks and the null-space policy.
//
//   PandaModel model;
//   model.update(q, qd);
//   const Jacobian& J = model.J_WE();           // rows [v; ω], base frame
//
// Frames: W the robot base, i the frame of joint/link i (URDF convention, joint about z), F the
// flange, H the hand (F turned by −π/4 about z), E the tool centre point (H moved 0.1034 m along
// z).
#include <array>

#include "control/panda_parameters.hpp"
#include "control/robot_model.hpp"

namespace ilosa::control {

class PandaModel final : public RobotModel {
 public:
  explicit PandaModel(const PandaParameters& params = panda_parameters());

  void update(const Vector7d& q, const Vector7d& qd) override;
  const Eigen::Isometry3d& X_WE() const override { return X_WE_; }
  const Jacobian& J_WE() const override { return J_WE_; }
  /// Computed on first use after update() (only the Λ-critical damping needs it per tick).
  const Matrix7d& mass_matrix() const override;
  const Vector7d& coriolis() const override { return coriolis_; }
  const Vector7d& gravity() const override { return gravity_; }

  /// Pose of link i (1..7) in W at the last update.
  const Eigen::Isometry3d& X_W_link(int i) const;

  /// Joint torques τ = M q̈ + C q̇ + g (recursive Newton–Euler; gravity optional).
  Vector7d inverse_dynamics(const Vector7d& q, const Vector7d& qd, const Vector7d& qdd,
                            bool with_gravity) const;

  /// Link 7 and the hand as one rigid body, in link 7's frame (the simulation merges them too).
  BodyInertia link7_with_hand() const;
  /// TCP pose in link 7's frame.
  Eigen::Isometry3d X_7E() const;
  const PandaParameters& parameters() const { return params_; }

  // Joint-space helpers for any q (each runs one evaluation; prefer update() in loops).
  Eigen::Isometry3d forward_kinematics(const Vector7d& q) const;
  Jacobian jacobian(const Vector7d& q) const;
  Matrix7d mass_matrix_at(const Vector7d& q) const;

 private:
  struct Kinematics {
    std::array<Eigen::Isometry3d, kNumJoints> X_Wi;  // link frames
    std::array<Eigen::Vector3d, kNumJoints> p_Wc;    // centres of mass in W
    std::array<Eigen::Matrix3d, kNumJoints> I_Wc;    // central inertias in W
    Eigen::Isometry3d X_WE;
  };
  void compute_kinematics(const Vector7d& q, Kinematics& kin) const;
  Jacobian jacobian_of(const Kinematics& kin) const;
  void mass_and_gravity(const Kinematics& kin, Matrix7d& M, Vector7d& g) const;
  Vector7d rnea(const Kinematics& kin, const Vector7d& qd, const Vector7d& qdd,
                bool with_gravity) const;

  PandaParameters params_;
  std::array<BodyInertia, kNumJoints> bodies_;  // links 1..7, link 7 merged with the hand
  std::array<Eigen::Isometry3d, kNumJoints> X_parent_joint_;
  Eigen::Isometry3d X_7E_;

  Kinematics kin_;
  Eigen::Isometry3d X_WE_ = Eigen::Isometry3d::Identity();
  Jacobian J_WE_ = Jacobian::Zero();
  mutable Matrix7d M_ = Matrix7d::Identity();
  mutable bool M_valid_ = false;
  Vector7d coriolis_ = Vector7d::Zero();
  Vector7d gravity_ = Vector7d::Zero();
};

/// Combines two bodies expressed in the same frame into one (masses, centre, parallel axes).
BodyInertia combine_bodies(const BodyInertia& a, const BodyInertia& b);
/// The same body expressed in another frame: X_AB maps B coordinates to A.
BodyInertia transform_body(const BodyInertia& body_B, const Eigen::Isometry3d& X_AB);

}  // namespace ilosa::control
