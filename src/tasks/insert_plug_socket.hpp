#pragma once
// The contact physics of the insert-plug task as a pure function of the TCP's kinematics (the
// scene force and the task's bookkeeping evaluate the same law). The plug is held rigidly by
// the gripper: its axis is the TCP's z axis and its tip lies `tip_offset_m` beyond the TCP. The
// socket is a vertical hole in a fixed block whose top face is at z = face_z_m; the block is a
// square of ±block_half_size_m about the hole's axis standing on the table:
//  * a tip below the face inside the block's square and off the axis by more than the tolerance
//    is inside the solid: it is pushed out through the surface it has penetrated least — the
//    face (held up), the hole's wall (in the hole) or the block's side (pushed out sideways) —
//    the usual nearest-surface rule of penalty contact. Outside the square nothing acts: a plug
//    that misses the block falls beside it onto the table (the robot's table, a held sphere);
//  * walls: the plug's tip and the point of its axis at the hole's mouth are pushed back towards
//    the hole's axis where they are more than `tolerance_m` off it (the clearance), and the
//    wall's normal force brings regularised Coulomb friction along the axis (a skewed plug jams);
//  * the socket's contact springs: an axial detent over [detent_start_m, detent_start_m +
//    detent_width_m] of depth, f = F_ins sin(2π s) upwards (s the fraction of the width), so a
//    push of at least F_ins is needed to pass and the plug is then held in; viscous rubbing
//    inside the hole; the hole's bottom at `depth_m` stops the plug.
#include "control/scene.hpp"
#include "control/types.hpp"

namespace ilosa::tasks {

struct PlugSocketContact {
  Eigen::Vector2d hole_xy_m = Eigen::Vector2d(0.45, 0.0);
  double face_z_m = 0.15;
  double depth_m = 0.02;            ///< full insertion depth of the tip
  double tolerance_m = 0.002;       ///< lateral clearance of the plug's axis in the hole
  double tip_offset_m = 0.03;       ///< plug tip beyond the TCP along the TCP's z axis
  double block_half_size_m = 0.04;  ///< the block's face: a square of this half side
  double insertion_force_n = 10.0;  ///< peak resistance of the detent
  double detent_start_m = 0.004;
  double detent_width_m = 0.008;
  double face_stiffness_n_per_m = 100000.0;  ///< 0.5 mm under 50 N (ω·h = 0.22 at 2 kg)
  double wall_stiffness_n_per_m = 100000.0;  ///< the block's plastic, like the face
  /// The bottom: 100 N (the most the arm pushes along the tool axis, docs/tasks.md) sink it
  /// 0.5 mm (ω·h = 0.32 on the hand's ~2 kg); damping ratio 0.3, so a plug arriving at
  /// 0.3 m/s meets 120 N of damping, not the 360 N of critical damping, and settles at once.
  double bottom_stiffness_n_per_m = 200000.0;
  double bottom_damping_ns_per_m = 400.0;
  double contact_damping_ns_per_m = 100.0;  ///< of the face, walls and sides (normal only)
  double axial_damping_ns_per_m = 20.0;     ///< rubbing inside the hole
  double wall_friction = 0.3;
  double slip_speed_m_per_s = 0.01;  ///< Coulomb regularisation below this slip speed
  /// The regularised friction is a damping μ f_n / v_s near zero slip; v_s grows with f_n so
  /// that it stays below this, which the explicit 1 ms step resolves on a Cartesian mass of
  /// ≥ 1 kg (without the cap a 100 N push on the face chattered at 2 cm/s).
  double max_friction_damping_ns_per_m = 1000.0;
};

struct PlugContact {
  double depth_m = 0.0;           ///< of the tip below the face (< 0 above it)
  double lateral_offset_m = 0.0;  ///< of the tip from the hole's axis
  bool on_face = false;           ///< held up by the face (outside the tolerance)
  bool on_side = false;           ///< pushed out of the block's side
  bool in_hole = false;           ///< below the face, inside the hole
  Eigen::Vector3d p_W_tip = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_W_tip = Eigen::Vector3d::Zero();    ///< force on the plug at the tip
  Eigen::Vector3d p_W_mouth = Eigen::Vector3d::Zero();  ///< axis point at the face height
  Eigen::Vector3d f_W_mouth = Eigen::Vector3d::Zero();  ///< wall force there
  double face_force_n = 0.0;
  double wall_force_n = 0.0;   ///< sum of the wall normal forces
  double axial_force_n = 0.0;  ///< detent + rubbing + wall friction + bottom, + = upwards
  Eigen::Vector3d total_force_W() const { return f_W_tip + f_W_mouth; }
};

Eigen::Vector3d plug_tip(const PlugSocketContact& socket, const Eigen::Isometry3d& X_WE);

PlugContact evaluate_plug_contact(const PlugSocketContact& socket,
                                  const control::BodyKinematics& tcp);

/// Scene force applying the law to the hand (kHand).
control::SceneForce make_plug_socket_force(const PlugSocketContact& socket);

}  // namespace ilosa::tasks
