#include "tasks/task.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::tasks {

double TaskIntent::duration_s() const { return path.empty() ? 0.0 : path.back().time_s; }

Eigen::Vector3d TaskIntent::position_at(double time_s) const {
  ILOSA_DEMAND(!path.empty());
  if (time_s <= path.front().time_s) return path.front().p_WE_m;
  if (time_s >= path.back().time_s) return path.back().p_WE_m;
  const auto after = std::upper_bound(path.begin(), path.end(), time_s,
                                      [](double t, const Waypoint& w) { return t < w.time_s; });
  const Waypoint& b = *after;
  const Waypoint& a = *(after - 1);
  const double s = (time_s - a.time_s) / (b.time_s - a.time_s);
  return a.p_WE_m + s * (b.p_WE_m - a.p_WE_m);
}

PathPoint TaskIntent::closest_point(const Eigen::Vector3d& p_W_m, double time_from_s,
                                    double time_to_s) const {
  ILOSA_DEMAND(!path.empty());
  PathPoint best;
  best.p_W_m = path.front().p_WE_m;
  best.distance_m = (p_W_m - best.p_W_m).norm();
  best.time_s = path.front().time_s;
  bool found = false;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Waypoint& a = path[i];
    const Waypoint& b = path[i + 1];
    if (b.time_s < time_from_s || a.time_s > time_to_s) continue;
    const Eigen::Vector3d ab = b.p_WE_m - a.p_WE_m;
    const double length2 = ab.squaredNorm();
    const double s =
        length2 > 0.0 ? std::clamp((p_W_m - a.p_WE_m).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d p = a.p_WE_m + s * ab;
    const double distance = (p_W_m - p).norm();
    // Ties go to the earlier segment: progress along a path that stops and goes on.
    if (!found || distance < best.distance_m - 1e-12) {
      found = true;
      best.p_W_m = p;
      best.distance_m = distance;
      best.time_s = a.time_s + s * (b.time_s - a.time_s);
      best.tangent_W =
          length2 > 0.0 ? Eigen::Vector3d(ab / std::sqrt(length2)) : Eigen::Vector3d::Zero();
    }
  }
  return best;
}

const ForceRegion* TaskIntent::force_region_at(const Eigen::Vector3d& p_W_m) const {
  for (const ForceRegion& region : force_regions) {
    if ((p_W_m - region.center_W_m).norm() <= region.radius_m) return &region;
  }
  return nullptr;
}

void TaskIntent::validate(const std::string& task_name) const {
  const std::string who = "task '" + task_name + "' intent: ";
  require(path.size() >= 2, who, "the path needs at least 2 waypoints, got ", path.size());
  require(path.front().time_s == 0.0, who, "the path must start at t = 0, got ",
          path.front().time_s);
  for (std::size_t i = 0; i < path.size(); ++i) {
    require(path[i].p_WE_m.allFinite() && std::isfinite(path[i].time_s), who, "waypoint ", i,
            " is not finite");
    require(i == 0 || path[i].time_s > path[i - 1].time_s, who, "waypoint ", i,
            " time must increase, got ", path[i].time_s);
  }
  require(std::abs(Q_WE.norm() - 1.0) < 1e-6, who, "Q_WE must be a unit quaternion, norm ",
          Q_WE.norm());
  require(goal_W_m.allFinite(), who, "the goal is not finite");
  require(goal_tolerance_m > 0.0, who, "goal_tolerance_m must be > 0, got ", goal_tolerance_m);
  require(loops >= 1, who, "loops must be >= 1, got ", loops);
  require(gripper_width_m >= 0.0 && gripper_width_m <= 0.08, who,
          "gripper_width_m must be in [0, 0.08], got ", gripper_width_m);
  for (std::size_t i = 0; i < force_regions.size(); ++i) {
    const ForceRegion& r = force_regions[i];
    require(r.center_W_m.allFinite() && r.radius_m > 0.0 &&
                std::abs(r.direction_W.norm() - 1.0) < 1e-6 && r.force_n >= 0.0,
            who, "force region ", i,
            " needs a finite centre, radius > 0, unit direction and force >= 0");
  }
}

}  // namespace ilosa::tasks
