#include "tasks/insert_plug_socket.hpp"
#include "common/math_constants.hpp"

#include <algorithm>
#include <cmath>

namespace ilosa::tasks {
namespace {

constexpr double kTwoPi = 2 * kPi;

Eigen::Vector3d point_velocity(const control::BodyKinematics& tcp, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d v = tcp.V_WB.head<3>();
  const Eigen::Vector3d w = tcp.V_WB.tail<3>();
  return v + w.cross(p_W - tcp.X_WB.translation());
}

/// Horizontal wall force on an axis point that is off the hole's axis by more than the
/// tolerance (zero otherwise); adds its magnitude to `normal_sum`.
Eigen::Vector3d wall_force(const PlugSocketContact& s, const Eigen::Vector3d& p_W,
                           const Eigen::Vector3d& v_W, double& normal_sum) {
  const Eigen::Vector2d e = p_W.head<2>() - s.hole_xy_m;
  const double offset = e.norm();
  const double penetration = offset - s.tolerance_m;
  if (penetration <= 0.0 || offset < 1e-12) return Eigen::Vector3d::Zero();
  const Eigen::Vector2d outward = e / offset;
  const double f = std::max(0.0, s.wall_stiffness_n_per_m * penetration +
                                     s.contact_damping_ns_per_m * v_W.head<2>().dot(outward));
  normal_sum += f;
  return Eigen::Vector3d(-f * outward.x(), -f * outward.y(), 0.0);
}

}  // namespace

Eigen::Vector3d plug_tip(const PlugSocketContact& socket, const Eigen::Isometry3d& X_WE) {
  return X_WE.translation() + socket.tip_offset_m * X_WE.linear().col(2);
}

PlugContact evaluate_plug_contact(const PlugSocketContact& s, const control::BodyKinematics& tcp) {
  PlugContact out;
  out.p_W_tip = plug_tip(s, tcp.X_WB);
  out.depth_m = s.face_z_m - out.p_W_tip.z();
  out.lateral_offset_m = (out.p_W_tip.head<2>() - s.hole_xy_m).norm();
  out.p_W_mouth = out.p_W_tip;
  const Eigen::Vector2d r = out.p_W_tip.head<2>() - s.hole_xy_m;
  const double side = s.block_half_size_m - std::max(std::abs(r.x()), std::abs(r.y()));
  if (out.depth_m <= 0.0 || side < 0.0) return out;
  const Eigen::Vector3d v_tip = point_velocity(tcp, out.p_W_tip);
  const double outside = out.lateral_offset_m - s.tolerance_m;
  if (outside > 0.0 && side < outside && side < out.depth_m) {
    // Against the block's side: pushed out horizontally (the block's plastic, like the face).
    const int axis = std::abs(r.x()) >= std::abs(r.y()) ? 0 : 1;
    const double sign = r[axis] >= 0.0 ? 1.0 : -1.0;
    const double f_n = std::max(
        0.0, s.wall_stiffness_n_per_m * side - s.contact_damping_ns_per_m * sign * v_tip[axis]);
    out.on_side = true;
    out.f_W_tip[axis] = sign * f_n;
    return out;
  }
  if (outside > 0.0 && out.depth_m < outside) {
    // On the face: held up, with friction against sliding over it.
    const double f_n = std::max(
        0.0, s.face_stiffness_n_per_m * out.depth_m - s.contact_damping_ns_per_m * v_tip.z());
    const Eigen::Vector3d v_t(v_tip.x(), v_tip.y(), 0.0);
    const double v_s =
        std::max(s.slip_speed_m_per_s, s.wall_friction * f_n / s.max_friction_damping_ns_per_m);
    out.on_face = true;
    out.face_force_n = f_n;
    out.f_W_tip = -s.wall_friction * f_n * v_t / std::sqrt(v_t.squaredNorm() + v_s * v_s) +
                  Eigen::Vector3d(0.0, 0.0, f_n);
    return out;
  }
  out.in_hole = true;
  double wall_sum = 0.0;
  out.f_W_tip = wall_force(s, out.p_W_tip, v_tip, wall_sum);
  // The plug's axis point at the face height (the hole's mouth), if the plug is that long.
  const Eigen::Vector3d axis_W = tcp.X_WB.linear().col(2);
  if (axis_W.z() < -0.1) {
    const double back = std::min(out.depth_m / -axis_W.z(), s.tip_offset_m);
    out.p_W_mouth = out.p_W_tip - back * axis_W;
    out.f_W_mouth = wall_force(s, out.p_W_mouth, point_velocity(tcp, out.p_W_mouth), wall_sum);
  }
  out.wall_force_n = wall_sum;
  double axial = -s.axial_damping_ns_per_m * v_tip.z();
  const double v_s =
      std::max(s.slip_speed_m_per_s, s.wall_friction * wall_sum / s.max_friction_damping_ns_per_m);
  axial -= s.wall_friction * wall_sum * v_tip.z() / std::sqrt(v_tip.z() * v_tip.z() + v_s * v_s);
  const double detent = (out.depth_m - s.detent_start_m) / s.detent_width_m;
  if (detent > 0.0 && detent < 1.0) axial += s.insertion_force_n * std::sin(kTwoPi * detent);
  const double below_bottom = out.depth_m - s.depth_m;
  if (below_bottom > 0.0) {
    axial += std::max(
        0.0, s.bottom_stiffness_n_per_m * below_bottom - s.bottom_damping_ns_per_m * v_tip.z());
  }
  out.axial_force_n = axial;
  out.f_W_tip.z() += axial;
  return out;
}

control::SceneForce make_plug_socket_force(const PlugSocketContact& socket) {
  return [socket](control::ForceContext& context) {
    const PlugContact c = evaluate_plug_contact(socket, context.body(control::kHand));
    if (!c.on_face && !c.in_hole && !c.on_side) return;
    context.apply_force(control::kHand, c.p_W_tip, c.f_W_tip);
    if (!c.f_W_mouth.isZero()) context.apply_force(control::kHand, c.p_W_mouth, c.f_W_mouth);
  };
}

}  // namespace ilosa::tasks
