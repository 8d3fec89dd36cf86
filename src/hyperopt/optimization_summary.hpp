#pragma once
// What one minimisation did: where it ended, why, and at what cost.
#include <limits>
#include <string>

#include <Eigen/Core>

#include "hyperopt/status.hpp"

namespace ilosa::hyperopt {

struct OptimizationSummary {
  /// Registry name of the backend that produced this summary, e.g. "nlopt-lbfgs".
  std::string optimizer;
  /// The best feasible point seen (lowest value; the earliest on ties), or the start point if
  /// none was feasible. Always inside the bounds.
  Eigen::VectorXd x;
  /// f(x); +infinity when no feasible point was seen.
  double value = std::numeric_limits<double>::infinity();
  /// ∇f(x) (empty when no feasible point was seen).
  Eigen::VectorXd gradient;
  /// ‖x − Π(x − ∇f(x))‖∞, the first-order optimality measure on the box; +infinity if none.
  double projected_gradient_norm = std::numeric_limits<double>::infinity();
  /// f at the point the solver started from (+infinity if infeasible).
  double initial_value = std::numeric_limits<double>::infinity();
  /// Why the solver stopped.
  Status status = Status::failure;
  /// The backend's own words plus ilosa's reason when ilosa stopped it.
  std::string message;
  /// Calls of Objective::evaluate.
  int evaluations = 0;
  /// Of those, the calls that returned an infeasible (non-finite) result.
  int infeasible_evaluations = 0;
  /// Solver iterations, or -1 when the backend does not report them (NLopt).
  int iterations = -1;
  /// Wall-clock time of the minimisation.
  double seconds = 0;

  /// Whether x may be used: is_usable(status) and a finite value.
  bool usable() const;

  /// One line for logs: optimizer, status, initial → final value, evaluations, time.
  std::string brief_report() const;
};

}  // namespace ilosa::hyperopt
