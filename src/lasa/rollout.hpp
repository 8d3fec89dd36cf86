#pragma once
// Euler roll-outs of a velocity field and the convergence map (docs/lasa.md).
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace ilosa::lasa {

using VelocityField = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;

struct Rollout {
  Eigen::MatrixXd positions;  ///< (steps + 1) × 2, the start first
  bool reached_goal = false;  ///< stopped within the tolerance of the goal
};

/// x_{k+1} = x_k + dt f(x_k) from `start` for at most `max_steps` steps; stops before a step as
/// soon as |x_k − goal| ≤ tolerance (so the last point is the first one inside). InvalidInput
/// for dt ≤ 0, max_steps < 0 or tolerance ≤ 0; a non-finite velocity ends the roll-out there.
Rollout rollout(const VelocityField& field, const Eigen::Vector2d& start, double dt, int max_steps,
                const Eigen::Vector2d& goal, double tolerance);

/// The steps of a roll-out lasting `factor` × `duration` at time step `dt` (rounded down).
int rollout_steps(double duration, double dt, double factor);

/// From a grid × grid lattice of starts spanning [lower, upper] (corners included, row-major
/// with x fastest), which roll-outs reach the goal.
struct ConvergenceMap {
  Eigen::Vector2d lower, upper;
  int grid = 0;
  double dt = 0;
  int max_steps = 0;
  std::vector<bool> reached;  ///< grid × grid
  double fraction() const;
  Eigen::MatrixXd starts() const;  ///< grid² × 2
};

ConvergenceMap convergence_map(const VelocityField& field, const Eigen::Vector2d& lower,
                               const Eigen::Vector2d& upper, int grid, double dt, int max_steps,
                               const Eigen::Vector2d& goal, double tolerance);

}  // namespace ilosa::lasa
