#pragma once
// The contact physics of the wipe-board task, as pure functions of the TCP's kinematics so that
// the scene force and the task's bookkeeping evaluate the very same law:
//  * a flat sponge pad held by the gripper, pressed on a horizontal board: a penalty contact
//    (linear spring-damper in the sponge's compression, never pulling) with regularised Coulomb
//    friction at the pad's centre;
// (The obstacle of the task's variant is a box the arm's own spheres and the held pad collide
// with: control::ObstacleBox, control/table.hpp.)
// Simbody's own compliant contact would not tell the task the normal force per wiped spot (its
// forces are not reported through the scene API), hence custom scene forces.
#include "control/scene.hpp"
#include "control/types.hpp"

namespace ilosa::tasks {

/// A horizontal board (a slab: its surface at z = surface_z_m, `thickness_m` thick, of half
/// sizes board_half_size_m) and a sponge pad on the TCP. The pad's centre inside the slab is
/// pushed out through the surface it has penetrated least: the top (the wiping contact, with
/// friction), an edge (sideways) or the underside (down); outside the slab nothing acts. The pad's
/// face is a disc of pad_radius_m centred pad_offset_m beyond the TCP along the TCP's z axis (the
/// approach axis, pointing down at the start pose).
struct SpongeBoardContact {
  Eigen::Vector2d board_center_xy_m = Eigen::Vector2d(0.45, 0.0);
  Eigen::Vector2d board_half_size_m = Eigen::Vector2d(0.2, 0.15);  ///< beyond it, no board
  double surface_z_m = 0.25;
  /// 5 cm (a board on its block): thicker than the sponge's compression under the largest push
  /// of the arm, so a hard press stays a press on the top face (a 2 cm slab let a pad pressed
  /// more than 1 cm be pushed out through the underside).
  double thickness_m = 0.05;
  double pad_offset_m = 0.02;
  double pad_radius_m = 0.03;
  /// Sponge compression: a kitchen sponge is about 5 kN/m; with the arm's 600 N/m in series a
  /// 3 cm deep attractor presses with ~16 N.
  double stiffness_n_per_m = 5000.0;
  /// The sponge is this thick: compressed further, the pad's rigid backing presses on the board,
  /// as stiff as the table (the largest push, 250 N = 5000 N/m × 5 cm of clipped error, then
  /// compresses it 1.5 cm + 1.75 mm instead of 5 cm).
  double sponge_thickness_m = 0.015;
  double backing_stiffness_n_per_m = 1e5;
  double damping_ns_per_m = 100.0;    ///< about half of critical for the arm's ~2 kg at the TCP
  double friction_coefficient = 0.3;  ///< sponge on a whiteboard
  /// Coulomb friction is regularised as μ f_n v_t / √(|v_t|² + v_s²): below v_s the pad slips
  /// slowly instead of sticking. μ f_n / v_s is a damping the explicit 1 ms step must resolve.
  double slip_speed_m_per_s = 0.01;
  /// v_s grows with f_n so that μ f_n / v_s stays below this (a hard press would otherwise make
  /// the friction a damping the 1 ms step cannot resolve on a ~1 kg Cartesian mass).
  double max_friction_damping_ns_per_m = 1000.0;
};

/// One evaluation of the pad–board contact.
struct PadContact {
  bool in_contact = false;      ///< the wiping face on the board's top (not an edge or underside)
  double normal_force_n = 0.0;  ///< ≥ 0, along +z on the pad
  double penetration_m = 0.0;   ///< sponge compression (> 0 in contact)
  Eigen::Vector3d p_W_pad = Eigen::Vector3d::Zero();      ///< pad centre
  Eigen::Vector3d p_W_contact = Eigen::Vector3d::Zero();  ///< pad centre projected on the board
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force of the board on the pad (N, in W)
};

/// Pad centre of a TCP pose.
Eigen::Vector3d pad_center(const SpongeBoardContact& contact, const Eigen::Isometry3d& X_WE);

/// The contact law at one TCP pose and velocity (V_WE = [v; ω] in W).
PadContact evaluate_pad_contact(const SpongeBoardContact& contact,
                                const control::BodyKinematics& tcp);

/// A scene force applying the law to the hand (kHand), for SimbodyPanda::add_scene_force.
control::SceneForce make_pad_contact_force(const SpongeBoardContact& contact);

}  // namespace ilosa::tasks
