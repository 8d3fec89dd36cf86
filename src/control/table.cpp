#include "control/table.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::control {

std::vector<CollisionSphere> panda_collision_spheres() {
  // The hand's fingers span ±7 cm along the hand's y axis, which is link 7's (1, 1, 0)/√2 (the
  // hand is turned −π/4 about the flange).
  const Eigen::Vector3d hand_y = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Vector3d hand_centre(0.0, 0.0, 0.167);
  return {
      {3, Eigen::Vector3d(0.0, 0.0, 0.0), 0.06},             // elbow, joint 3 side
      {4, Eigen::Vector3d(0.0, 0.0, 0.0), 0.06},             // elbow, joint 4
      {4, Eigen::Vector3d(-0.0825, 0.12, 0.0), 0.05},        // forearm
      {4, Eigen::Vector3d(-0.0825, 0.25, 0.0), 0.05},        // forearm
      {5, Eigen::Vector3d(0.0, 0.0, 0.0), 0.06},             // wrist (joints 5 and 6)
      {6, Eigen::Vector3d(0.088, 0.0, 0.0), 0.05},           // joint 7
      {7, Eigen::Vector3d(0.0, 0.0, 0.107), 0.05},           // flange
      {7, hand_centre + 0.07 * hand_y, 0.03},                // hand, one finger side
      {7, hand_centre - 0.07 * hand_y, 0.03},                // hand, the other
      {7, Eigen::Vector3d(0.0, 0.0, 0.107 + 0.1034), 0.01},  // fingertips (the TCP)
  };
}

void TableOptions::validate() const {
  require(std::isfinite(z_m) && z_m <= 0.5, "table: z_m must be finite and <= 0.5, got ", z_m);
  require(stiffness_n_per_m > 0.0 && stiffness_n_per_m <= 1e6,
          "table: stiffness_n_per_m must be in (0, 1e6], got ", stiffness_n_per_m);
  require(damping_ns_per_m >= 0.0, "table: damping_ns_per_m must be >= 0, got ", damping_ns_per_m);
  require(friction >= 0.0 && friction <= 2.0, "table: friction must be in [0, 2], got ", friction);
  require(slip_speed_m_per_s > 0.0 && max_friction_damping_ns_per_m > 0.0,
          "table: slip_speed_m_per_s and max_friction_damping_ns_per_m must be > 0");
  for (const CollisionSphere& s : spheres) {
    require(s.link >= 1 && s.link <= 7, "table: a collision sphere's link must be 1..7, got ",
            s.link);
    require(s.p_L_m.allFinite() && s.radius_m > 0.0 && s.radius_m < 0.5,
            "table: a collision sphere needs a finite centre and a radius in (0, 0.5), got ",
            s.radius_m);
  }
}

Eigen::Vector3d table_force_on_sphere(const TableOptions& t, const Eigen::Vector3d& c_W,
                                      double radius_m, const Eigen::Vector3d& v_W) {
  const double penetration = t.z_m - (c_W.z() - radius_m);
  if (penetration <= 0.0) return Eigen::Vector3d::Zero();
  // The damper may slow the sphere's approach but never pull it down onto the table.
  const double f_n =
      std::max(0.0, t.stiffness_n_per_m * penetration - t.damping_ns_per_m * v_W.z());
  const Eigen::Vector2d v_t = v_W.head<2>();
  const double v_s =
      std::max(t.slip_speed_m_per_s, t.friction * f_n / t.max_friction_damping_ns_per_m);
  const Eigen::Vector2d f_t = -t.friction * f_n * v_t / std::sqrt(v_t.squaredNorm() + v_s * v_s);
  return Eigen::Vector3d(f_t.x(), f_t.y(), f_n);
}

void ObstacleBox::validate() const {
  require(min_W_m.allFinite() && max_W_m.allFinite() && (max_W_m.array() > min_W_m.array()).all(),
          "obstacle box: max_W_m must exceed min_W_m on every axis, got min [", min_W_m.transpose(),
          "] max [", max_W_m.transpose(), "]");
  require(stiffness_n_per_m > 0.0 && stiffness_n_per_m <= 1e6 && damping_ns_per_m >= 0.0,
          "obstacle box: stiffness_n_per_m must be in (0, 1e6] and damping_ns_per_m >= 0, got ",
          stiffness_n_per_m, " and ", damping_ns_per_m);
}

SphereContact obstacle_force_on_sphere(const ObstacleBox& box, const Eigen::Vector3d& c_W,
                                       double radius_m, const Eigen::Vector3d& v_W) {
  SphereContact out;
  const Eigen::Vector3d closest = c_W.cwiseMax(box.min_W_m).cwiseMin(box.max_W_m);
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // outward normal of the box at the contact
  const double distance = (c_W - closest).norm();
  if (distance > 1e-12) {
    if (distance >= radius_m) return out;
    n_W = (c_W - closest) / distance;
    out.penetration_m = radius_m - distance;
  } else {
    // The centre is inside the box: out through the nearest face.
    double best = 1e300;
    for (int axis = 0; axis < 3; ++axis) {
      const double to_min = c_W[axis] - box.min_W_m[axis];
      const double to_max = box.max_W_m[axis] - c_W[axis];
      if (to_min < best) {
        best = to_min;
        n_W = -Eigen::Vector3d::Unit(axis);
      }
      if (to_max < best) {
        best = to_max;
        n_W = Eigen::Vector3d::Unit(axis);
      }
    }
    out.penetration_m = radius_m + best;
  }
  const double f = std::max(
      0.0, box.stiffness_n_per_m * out.penetration_m - box.damping_ns_per_m * v_W.dot(n_W));
  out.f_W = f * n_W;
  out.p_W = c_W - radius_m * n_W;
  return out;
}

}  // namespace ilosa::control
