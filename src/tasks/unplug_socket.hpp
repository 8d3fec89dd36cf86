#pragma once
// The contact of the unplug task as geometry (the scene force and the tests evaluate the same
// law). The plug hangs `plug_length_m` below the TCP along the TCP's z axis (pointing down at
// the task's pose); seated, its tip is at the bottom of a vertical hole in a socket block:
//  * the block: a square of ±block_half_size_m about the hole's axis, from the table up to its
//    face at the seated TCP's height; the hole: radius `hole_clearance_m` about the axis, from
//    the face down to plug_length_m below it;
//  * a tip below the face inside the block's square is in the hole when it is within the
//    clearance; otherwise it is inside the solid and is pushed out through the surface it has
//    penetrated least (the face, the hole's wall or the block's side), a spring-damper;
//  * in the hole only: the socket's lateral spring towards the axis (the plug's give in the
//    socket), its damping, and, until the plug is pulled out, the latched detent (an axial spring
//    that lets go at release_force_n); the hole's bottom stops the plug.
// Outside the block nothing acts: a plug beside it falls onto the table.
#include "control/scene.hpp"
#include "control/types.hpp"

namespace ilosa::tasks {

struct UnplugSocket {
  Eigen::Vector3d seat_W_m = Eigen::Vector3d(0.45, 0.0, 0.2);  ///< TCP with the plug seated
  double plug_length_m = 0.015;                                ///< below the TCP; the hole's depth
  double hole_clearance_m = 0.004;  ///< radius of free play of the plug's tip about the axis
  double block_half_size_m = 0.03;
  double release_force_n = 30.0;
  double detent_stiffness_n_per_m = 1e4;
  double lateral_stiffness_n_per_m = 2000.0;
  double damping_ns_per_m = 50.0;
  /// The block's plastic (face, walls, sides, bottom): 0.5 mm under 50 N; ω·h = 0.22 at 2 kg.
  double solid_stiffness_n_per_m = 1e5;
  double solid_damping_ns_per_m = 200.0;
};

/// What the detent remembers (it lets go once).
struct DetentLatch {
  bool released = false;
  double release_time_s = -1.0;
  double peak_pull_force_n = 0.0;  ///< largest holding force while latched
};

struct UnplugContact {
  Eigen::Vector3d p_W_tip = Eigen::Vector3d::Zero();
  double depth_m = 0.0;           ///< of the tip below the face (< 0 above it)
  double lateral_offset_m = 0.0;  ///< of the tip from the hole's axis
  bool in_hole = false;
  bool in_solid = false;                          ///< pushed out of the block (face, wall or side)
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< on the plug, at the tip
};

/// The contact at one TCP pose and velocity; updates the latch (release) when given.
UnplugContact evaluate_unplug_contact(const UnplugSocket& socket,
                                      const control::BodyKinematics& tcp, DetentLatch* latch,
                                      double time_s);

}  // namespace ilosa::tasks
