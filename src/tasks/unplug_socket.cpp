#include "tasks/unplug_socket.hpp"

#include <algorithm>
#include <cmath>

namespace ilosa::tasks {

UnplugContact evaluate_unplug_contact(const UnplugSocket& s, const control::BodyKinematics& tcp,
                                      DetentLatch* latch, double time_s) {
  UnplugContact out;
  const Eigen::Vector3d axis_E_W = tcp.X_WB.linear().col(2);
  out.p_W_tip = tcp.X_WB.translation() + s.plug_length_m * axis_E_W;
  const Eigen::Vector3d v =
      tcp.V_WB.head<3>() + tcp.V_WB.tail<3>().cross(out.p_W_tip - tcp.X_WB.translation());
  const double face_z = s.seat_W_m.z();
  out.depth_m = face_z - out.p_W_tip.z();
  const Eigen::Vector2d r = out.p_W_tip.head<2>() - s.seat_W_m.head<2>();
  out.lateral_offset_m = r.norm();
  const bool in_square =
      std::abs(r.x()) <= s.block_half_size_m && std::abs(r.y()) <= s.block_half_size_m;
  if (out.depth_m <= 0.0 || !in_square) return out;

  // Penetrations of the solid's surfaces; in the hole the wall's is <= 0.
  const double wall = out.lateral_offset_m - s.hole_clearance_m;
  const double face = out.depth_m;
  const double side = s.block_half_size_m - std::max(std::abs(r.x()), std::abs(r.y()));
  const double k = s.solid_stiffness_n_per_m;
  const double c = s.solid_damping_ns_per_m;
  if (wall > 0.0 && (face < wall || side < wall)) {
    out.in_solid = true;
    if (face <= side) {  // on the face: held up
      out.f_W.z() = std::max(0.0, k * face - c * v.z());
    } else {  // against the block's side: pushed out horizontally
      const int axis = std::abs(r.x()) >= std::abs(r.y()) ? 0 : 1;
      const double sign = r[axis] >= 0.0 ? 1.0 : -1.0;
      out.f_W[axis] = sign * std::max(0.0, k * side - c * sign * v[axis]);
    }
    return out;
  }
  out.in_hole = true;
  // The socket's lateral give towards the axis, and its wall beyond the clearance.
  const Eigen::Vector2d v_r = v.head<2>();
  Eigen::Vector2d f_lateral = -s.lateral_stiffness_n_per_m * r - s.damping_ns_per_m * v_r;
  if (wall > 0.0) {
    const Eigen::Vector2d outward = r / out.lateral_offset_m;
    f_lateral -= std::max(0.0, k * wall + c * v_r.dot(outward)) * outward;
  }
  out.f_W.head<2>() = f_lateral;
  // Axial: the latched detent about the seat, then the hole's bottom.
  const double travel = s.plug_length_m - out.depth_m;  // above the seated position
  if (latch != nullptr && !latch->released &&
      s.detent_stiffness_n_per_m * travel > s.release_force_n) {
    latch->released = true;
    latch->release_time_s = time_s;
  }
  const bool latched = latch == nullptr || !latch->released;
  if (latched) {
    out.f_W.z() -= s.detent_stiffness_n_per_m * travel + s.damping_ns_per_m * v.z();
    if (latch != nullptr)
      latch->peak_pull_force_n =
          std::max(latch->peak_pull_force_n, s.detent_stiffness_n_per_m * travel);
  } else {
    out.f_W.z() -= s.damping_ns_per_m * v.z();  // rubbing in the hole
  }
  // The hole's bottom stops a plug pushed in past its seat, latched or not (the detent alone
  // would let the controller's 100 N sink it 1 cm through the block).
  if (travel < 0.0) out.f_W.z() += std::max(0.0, -k * travel - c * v.z());
  return out;
}

}  // namespace ilosa::tasks
