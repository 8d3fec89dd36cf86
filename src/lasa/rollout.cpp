#include "lasa/rollout.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::lasa {

Rollout rollout(const VelocityField& field, const Eigen::Vector2d& start, double dt, int max_steps,
                const Eigen::Vector2d& goal, double tolerance) {
  require(std::isfinite(dt) && dt > 0, "lasa roll-out: dt must be > 0, got ", dt);
  require(max_steps >= 0, "lasa roll-out: max_steps must be >= 0, got ", max_steps);
  require(std::isfinite(tolerance) && tolerance > 0, "lasa roll-out: tolerance must be > 0, got ",
          tolerance);
  std::vector<Eigen::Vector2d> points{start};
  Rollout out;
  Eigen::Vector2d x = start;
  for (int k = 0;; ++k) {
    if ((x - goal).norm() <= tolerance) {
      out.reached_goal = true;
      break;
    }
    if (k == max_steps) break;
    const Eigen::Vector2d v = field(x);
    if (!v.allFinite()) break;
    x += dt * v;
    points.push_back(x);
  }
  out.positions.resize(static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i)
    out.positions.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return out;
}

int rollout_steps(double duration, double dt, double factor) {
  require(dt > 0 && duration >= 0 && factor > 0, "lasa roll-out: bad duration ", duration, ", dt ",
          dt, " or factor ", factor);
  // The small slack keeps 1.5 × 999 steps of dt from rounding down to one step fewer.
  return static_cast<int>(std::floor(factor * duration / dt + 1e-9));
}

double ConvergenceMap::fraction() const {
  if (reached.empty()) return 0;
  std::size_t hits = 0;
  for (bool r : reached) hits += r ? 1 : 0;
  return static_cast<double>(hits) / static_cast<double>(reached.size());
}

Eigen::MatrixXd ConvergenceMap::starts() const {
  Eigen::MatrixXd s(grid * grid, 2);
  for (int iy = 0; iy < grid; ++iy)
    for (int ix = 0; ix < grid; ++ix) {
      const double fx = grid > 1 ? static_cast<double>(ix) / (grid - 1) : 0.5;
      const double fy = grid > 1 ? static_cast<double>(iy) / (grid - 1) : 0.5;
      s.row(iy * grid + ix) << lower.x() + fx * (upper.x() - lower.x()),
          lower.y() + fy * (upper.y() - lower.y());
    }
  return s;
}

ConvergenceMap convergence_map(const VelocityField& field, const Eigen::Vector2d& lower,
                               const Eigen::Vector2d& upper, int grid, double dt, int max_steps,
                               const Eigen::Vector2d& goal, double tolerance) {
  require(grid >= 2, "lasa convergence map: grid must be >= 2, got ", grid);
  require((upper.array() > lower.array()).all(),
          "lasa convergence map: the box's upper corner must exceed its lower one");
  ConvergenceMap map;
  map.lower = lower;
  map.upper = upper;
  map.grid = grid;
  map.dt = dt;
  map.max_steps = max_steps;
  const Eigen::MatrixXd starts = map.starts();
  map.reached.resize(static_cast<std::size_t>(starts.rows()));
  for (Eigen::Index i = 0; i < starts.rows(); ++i)
    map.reached[static_cast<std::size_t>(i)] =
        rollout(field, starts.row(i).transpose(), dt, max_steps, goal, tolerance).reached_goal;
  return map;
}

}  // namespace ilosa::lasa
