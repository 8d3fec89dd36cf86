#pragma once
// The numbers of the Franka Emika Panda (docs/control.md, "Robot and controller"): kinematics in
// URDF form, limits, inertial parameters of the links and the hand, and the joint friction
// identified by Gaz et al. (RA-L 2019). The dynamic parameters are the community's standard set,
// not official Franka values.
#include <array>

#include "control/types.hpp"

namespace ilosa::control {

/// Mass properties of one rigid body in its own frame.
struct BodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d p_com_m = Eigen::Vector3d::Zero();     ///< centre of mass in the body frame
  Eigen::Matrix3d I_com_kgm2 = Eigen::Matrix3d::Zero();  ///< inertia about the centre of mass
};

struct PandaParameters {
  /// Joint i's frame relative to link i−1: translate by xyz, then roll about x; joint i turns
  /// about its own z.
  std::array<Eigen::Vector3d, kNumJoints> joint_xyz_m;
  std::array<double, kNumJoints> joint_roll_rad;
  double flange_offset_m = 0.107;                  ///< flange along link 7's z
  double hand_yaw_rad = -0.785398163397448309616;  ///< hand about the flange z (−π/4)
  double tcp_offset_m = 0.1034;                    ///< TCP along the hand's z

  Vector7d q_min_rad, q_max_rad, qd_max_rad_per_s, tau_max_nm, tau_rate_max_nm_per_s;
  /// The acceleration limits of the robot's motion generators (q̈_max), and the Cartesian ones:
  /// they bind commanded trajectories, not a torque-controlled arm (control/motion_peaks.hpp).
  Vector7d qdd_max_rad_per_s2;
  double tcp_acceleration_max_m_per_s2 = 13.0;
  double tcp_angular_acceleration_max_rad_per_s2 = 25.0;

  std::array<BodyInertia, kNumJoints> links;  ///< links 1..7, each in its joint frame
  BodyInertia hand;                           ///< in the flange frame

  /// Gaz et al. friction τ_f = φ1/(1+exp(−φ2(q̇+φ3))) − φ1/(1+exp(−φ2 φ3)), the torque the
  /// motor spends against friction (the friction acting on the joint is −τ_f).
  Vector7d friction_phi1_nm, friction_phi2_s_per_rad, friction_phi3_rad_per_s;

  /// Typical start pose q = [0, −π/4, 0, −3π/4, 0, π/2, π/4].
  Vector7d q_start_rad;

  double gravity_m_per_s2 = 9.81;
};

/// The parameters as collected in the project's panda.md.
const PandaParameters& panda_parameters();

/// Gaz et al. friction torque per joint at velocity qd (Nm, sign of the motor effort).
Vector7d panda_friction_torque(const PandaParameters& params, const Vector7d& qd_rad_per_s);

}  // namespace ilosa::control
