#pragma once
// examples/extending/restarting_optimizer.hpp: a user's own optimiser, built on a registered
// one: L-BFGS that, when its line search fails, starts once more from the best point with the
// budget left. A failed line search usually means the stored curvature pairs misled the search
// direction; a fresh start drops them. The restart's first call re-evaluates the best point (one
// call of the budget). Everything the conformance suite checks (budgets, infeasible points,
// exceptions, determinism) is the inner optimiser's, run twice.
#include <memory>
#include <string>

#include <hyperopt/registry.hpp>

namespace user_optimizers {

class RestartingOptimizer final : public ilosa::hyperopt::Optimizer {
 public:
  RestartingOptimizer(std::string name, std::string inner,
                      const ilosa::hyperopt::OptimizerOptions& options)
      : name_(std::move(name)), inner_(std::move(inner)), options_(options) {
    options_.validate();
  }

  std::string name() const override { return name_; }
  const ilosa::hyperopt::OptimizerOptions& options() const override { return options_; }

  ilosa::hyperopt::OptimizationSummary minimize(ilosa::hyperopt::Objective& f,
                                                const ilosa::hyperopt::Bounds& bounds,
                                                const Eigen::VectorXd& x0) const override {
    using ilosa::hyperopt::make_optimizer;
    auto first = make_optimizer(inner_, options_)->minimize(f, bounds, x0);
    first.optimizer = name_;
    ilosa::hyperopt::OptimizerOptions rest = options_;
    rest.max_evaluations = options_.max_evaluations - first.evaluations;
    rest.max_seconds = options_.max_seconds - first.seconds;
    if (first.status != ilosa::hyperopt::Status::line_search_failed || !first.usable() ||
        rest.max_evaluations < 2 || !(rest.max_seconds > 0))
      return first;
    auto second = make_optimizer(inner_, rest)->minimize(f, bounds, first.x);
    second.optimizer = name_;
    second.initial_value = first.initial_value;
    second.evaluations += first.evaluations;
    second.infeasible_evaluations += first.infeasible_evaluations;
    second.seconds += first.seconds;
    if (first.iterations >= 0 && second.iterations >= 0) second.iterations += first.iterations;
    second.message = first.message + "; restarted: " + second.message;
    return second;  // starts at first.x, so its best point is at least as good
  }

 private:
  std::string name_, inner_;
  ilosa::hyperopt::OptimizerOptions options_;
};

/// Adds "nlopt-lbfgs-restarted" to the optimiser registry; call once before reading configs.
inline void register_restarting_optimizer() {
  ilosa::hyperopt::optimizer_registry().add(
      "nlopt-lbfgs-restarted",
      "nlopt-lbfgs, restarted once from its best point after a failed "
      "line search (a user's optimiser)",
      [](const ilosa::hyperopt::OptimizerOptions& options) {
        return std::make_unique<RestartingOptimizer>("nlopt-lbfgs-restarted", "nlopt-lbfgs",
                                                     options);
      });
}

}  // namespace user_optimizers
