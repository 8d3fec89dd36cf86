#include "hyperopt/bound_corner_probe.hpp"

#include <chrono>
#include <cmath>

namespace ilosa::hyperopt {

OptimizationSummary minimize_with_corner_probe(const Optimizer& optimizer, Objective& f,
                                               const Bounds& bounds, const Eigen::VectorXd& x0) {
  const OptimizerOptions& options = optimizer.options();
  if (!options.probe_bound_corner || options.gradient_tolerance <= 0) {
    return optimizer.minimize(f, bounds, x0);
  }
  const auto started = std::chrono::steady_clock::now();
  Eigen::VectorXd g0(x0.size()), gc(x0.size());
  const double f0 = f.evaluate(x0, g0);
  if (!std::isfinite(f0) || !g0.allFinite()) return optimizer.minimize(f, bounds, x0);
  Eigen::VectorXd corner = x0;
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    if (g0(i) < 0) corner(i) = bounds.upper(i);
    if (g0(i) > 0) corner(i) = bounds.lower(i);
  }
  const double fc = f.evaluate(corner, gc);
  const bool better = std::isfinite(fc) && gc.allFinite() && fc < f0;
  if (better && bounds.projected_gradient_norm(corner, gc) <= options.gradient_tolerance) {
    OptimizationSummary summary;
    summary.optimizer = optimizer.name();
    summary.x = corner;
    summary.value = fc;
    summary.gradient = gc;
    summary.projected_gradient_norm = bounds.projected_gradient_norm(corner, gc);
    summary.initial_value = f0;
    summary.status = Status::converged_gradient_tolerance;
    summary.message = "bound-corner probe: the projected gradient vanishes at the corner";
    summary.evaluations = 2;
    summary.iterations = 1;
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return summary;
  }
  OptimizationSummary summary = optimizer.minimize(f, bounds, better ? corner : x0);
  summary.evaluations += 2;
  if (!std::isfinite(fc)) ++summary.infeasible_evaluations;
  summary.initial_value = f0;
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace ilosa::hyperopt
