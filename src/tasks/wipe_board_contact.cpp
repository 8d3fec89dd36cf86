#include "tasks/wipe_board_contact.hpp"

#include <algorithm>
#include <cmath>

namespace ilosa::tasks {
namespace {

/// Velocity of a point rigidly attached to the TCP.
Eigen::Vector3d point_velocity(const control::BodyKinematics& tcp, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d v = tcp.V_WB.head<3>();
  const Eigen::Vector3d w = tcp.V_WB.tail<3>();
  return v + w.cross(p_W - tcp.X_WB.translation());
}

}  // namespace

Eigen::Vector3d pad_center(const SpongeBoardContact& contact, const Eigen::Isometry3d& X_WE) {
  return X_WE.translation() + contact.pad_offset_m * X_WE.linear().col(2);
}

PadContact evaluate_pad_contact(const SpongeBoardContact& contact,
                                const control::BodyKinematics& tcp) {
  PadContact out;
  out.p_W_pad = pad_center(contact, tcp.X_WB);
  out.p_W_contact = Eigen::Vector3d(out.p_W_pad.x(), out.p_W_pad.y(), contact.surface_z_m);
  const Eigen::Vector2d offset = out.p_W_pad.head<2>() - contact.board_center_xy_m;
  const Eigen::Vector2d to_edge = contact.board_half_size_m - offset.cwiseAbs();
  const double penetration = contact.surface_z_m - out.p_W_pad.z();
  const double from_below = contact.thickness_m - penetration;
  if (to_edge.minCoeff() < 0.0 || penetration <= 0.0 || from_below < 0.0) return out;
  const Eigen::Vector3d v = point_velocity(tcp, out.p_W_pad);
  const int edge_axis = to_edge.x() <= to_edge.y() ? 0 : 1;
  const double edge = to_edge[edge_axis];
  if (edge < penetration || from_below < penetration) {
    // Through an edge or the underside: a normal spring-damper, never pulling.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    double depth = from_below;
    if (edge < from_below) {
      n[edge_axis] = offset[edge_axis] >= 0.0 ? 1.0 : -1.0;
      depth = edge;
    } else {
      n.z() = -1.0;
    }
    const double f =
        std::max(0.0, contact.stiffness_n_per_m * depth - contact.damping_ns_per_m * v.dot(n));
    out.in_contact = false;  // not the wiping face's contact: no wiping, no normal force
    out.penetration_m = depth;
    out.p_W_contact = out.p_W_pad;
    out.f_W = f * n;
    return out;
  }
  // Spring-damper in the compression (the sponge, then its backing); the damper may not make the
  // board pull the pad.
  const double spring =
      contact.stiffness_n_per_m * std::min(penetration, contact.sponge_thickness_m) +
      contact.backing_stiffness_n_per_m * std::max(0.0, penetration - contact.sponge_thickness_m);
  const double f_n = std::max(0.0, spring - contact.damping_ns_per_m * v.z());
  const Eigen::Vector3d v_t(v.x(), v.y(), 0.0);
  const double v_s =
      std::max(contact.slip_speed_m_per_s,
               contact.friction_coefficient * f_n / contact.max_friction_damping_ns_per_m);
  const Eigen::Vector3d f_t =
      -contact.friction_coefficient * f_n * v_t / std::sqrt(v_t.squaredNorm() + v_s * v_s);
  out.in_contact = f_n > 0.0;
  out.normal_force_n = f_n;
  out.penetration_m = penetration;
  out.f_W = f_t + Eigen::Vector3d(0.0, 0.0, f_n);
  return out;
}

control::SceneForce make_pad_contact_force(const SpongeBoardContact& contact) {
  return [contact](control::ForceContext& context) {
    const PadContact c = evaluate_pad_contact(contact, context.body(control::kHand));
    if (!c.f_W.isZero()) context.apply_force(control::kHand, c.p_W_contact, c.f_W);
  };
}

}  // namespace ilosa::tasks
