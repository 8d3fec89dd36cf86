#pragma once
// The world the simulated Panda stands in: a table plane at (or below) its base that the links,
// the hand and any held object collide with. Contact is an explicit penalty force on spheres
// that bound the arm (docs/control.md, "The table"): a sphere whose lowest point is below the
// plane is pushed up by a spring-damper in the penetration, with regularised Coulomb friction.
// Nothing else has a force: the table is the half-space below z_m, of infinite extent.
#include <vector>

#include <Eigen/Core>

namespace ilosa::control {

/// A sphere fixed on a link: `link` 1..7 (7 is link 7 with the hand), centre in that link's
/// joint frame (the frames of docs/reference/panda.md).
struct CollisionSphere {
  int link = 7;
  Eigen::Vector3d p_L_m = Eigen::Vector3d::Zero();
  double radius_m = 0.05;
  /// false: the table only, not the obstacle and body boxes (a held tool whose contact with a
  /// task's object the task models itself, e.g. push-box's pusher).
  bool collides_with_boxes = true;
};

/// Spheres that bound the Panda from the elbow to the fingertips (the shoulder and the upper
/// arm stay above z = 0.27 m at every joint position): elbow, forearm, wrist, flange, the hand's
/// two sides and the fingertips at the TCP (radius 1 cm).
std::vector<CollisionSphere> panda_collision_spheres();

struct TableOptions {
  bool enabled = true;
  double z_m = 0.0;  ///< the plane's height in W (the robot's base plane by default)
  /// 1e5 N/m: the largest force the controller can press with (5000 N/m × 0.05 m of clipped
  /// error = 250 N) sinks a sphere 2.5 mm; ω·h = 0.32 at 1 ms on a 1 kg link.
  double stiffness_n_per_m = 1e5;
  double damping_ns_per_m = 300.0;
  double friction = 0.5;
  double slip_speed_m_per_s = 0.01;  ///< Coulomb regularisation below this slip speed
  /// The regularised friction is a damping μ f_n / v_s at zero slip; v_s grows with f_n to keep
  /// it below this, which the explicit 1 ms step resolves on the hand's ~1 kg.
  double max_friction_damping_ns_per_m = 500.0;
  std::vector<CollisionSphere> spheres = panda_collision_spheres();
  void validate() const;
};

/// Force of the table on one sphere whose centre is at `c_W` moving at `v_W` (zero if apart).
/// The force acts at the sphere's lowest point.
Eigen::Vector3d table_force_on_sphere(const TableOptions& table, const Eigen::Vector3d& c_W,
                                      double radius_m, const Eigen::Vector3d& v_W);

/// A box fixed in W, its faces along W's axes (a shelf over a task's board): the table's spheres
/// — every link's, the hand's and held objects' — collide with it, as with the table, by a
/// penalty spring-damper (never pulling) along the normal from the box's nearest point to the
/// sphere's centre, or out through the nearest face if the centre is inside. No friction.
/// Outside the box grown by a sphere's radius nothing acts.
struct ObstacleBox {
  Eigen::Vector3d min_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W_m = Eigen::Vector3d::Zero();
  /// As the table's: a shelf is as rigid (the largest push the arm holds, 100 N, sinks a sphere
  /// 1 mm).
  double stiffness_n_per_m = 1e5;
  double damping_ns_per_m = 300.0;
  void validate() const;
};

struct SphereContact {
  double penetration_m = 0.0;                     ///< > 0 in contact
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force on the sphere (N, in W)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< where it acts: the sphere's deepest point
};

/// The box's force on a sphere (centre `c_W`, velocity `v_W` of its centre); zero if apart.
SphereContact obstacle_force_on_sphere(const ObstacleBox& box, const Eigen::Vector3d& c_W,
                                       double radius_m, const Eigen::Vector3d& v_W);

}  // namespace ilosa::control
