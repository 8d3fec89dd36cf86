#pragma once
// A solver-neutral minimiser of an Objective inside a box.
//
// Extension point: derive from Optimizer, implement name() and minimize(), add one line to
// registry.cpp; tests/hyperopt/optimizer_conformance_test.cpp then runs the shared checks
// (test functions, infeasible regions, budgets, determinism) on the new backend.
//
// Usage:
//   auto optimizer = make_optimizer("nlopt-lbfgs");
//   OptimizationSummary s = optimizer->minimize(objective, bounds, x0);
//   if (s.usable()) use(s.x);
#include <string>

#include <Eigen/Core>

#include "hyperopt/bounds.hpp"
#include "hyperopt/objective.hpp"
#include "hyperopt/optimization_summary.hpp"
#include "hyperopt/optimizer_options.hpp"

namespace ilosa::hyperopt {

class Optimizer {
 public:
  Optimizer() = default;
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;
  virtual ~Optimizer() = default;

  /// The registry name, e.g. "nlopt-lbfgs".
  virtual std::string name() const = 0;

  /// The options this optimiser was built with (already validated).
  virtual const OptimizerOptions& options() const = 0;

  /// Minimises f over the box from x0. Bad input (invalid bounds, x0 of the wrong size, not
  /// finite or outside the box, f.dimension() different from the bounds') throws InvalidInput;
  /// every solver outcome, including failures, is reported in the summary; an exception thrown
  /// by f propagates unchanged. Safe to call from several threads at once (with different
  /// objectives): implementations keep no mutable state.
  virtual OptimizationSummary minimize(Objective& f, const Bounds& bounds,
                                       const Eigen::VectorXd& x0) const = 0;
};

/// The input checks every minimize() starts with (see Optimizer::minimize).
void validate_problem(const Objective& f, const Bounds& bounds, const Eigen::VectorXd& x0);

}  // namespace ilosa::hyperopt
