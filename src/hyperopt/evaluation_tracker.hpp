#pragma once
// The layer between a solver backend and the user's Objective, shared by all backends so that
// they count, screen and report in the same way. It
//  * counts calls of f and refuses further calls once max_evaluations are spent or a stop is
//    requested (the backend then winds the solver down);
//  * screens results: a non-finite value or gradient entry makes the point infeasible;
//  * keeps the best feasible point seen (lowest value, earliest on ties) with its gradient, which
//    is what minimize() returns whatever point the solver itself ends on;
//  * requests a stop when a new best point passes the projected-gradient test, so that
//    gradient_tolerance means the same for every backend;
//  * catches exceptions from f, so none unwinds through solver code, and rethrows them once the
//    solver has returned;
//  * evaluates the start point before the solver runs (to detect an infeasible start) and
//    serves the solver's first request at the same point from that result, so the check costs
//    no extra call of f.
// Not thread-safe: one tracker per minimisation.
#include <exception>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "hyperopt/bounds.hpp"
#include "hyperopt/objective.hpp"
#include "hyperopt/optimization_summary.hpp"
#include "hyperopt/optimizer_options.hpp"
#include "hyperopt/status.hpp"

namespace ilosa::hyperopt {

class EvaluationTracker {
 public:
  enum class Outcome {
    feasible,    ///< value and gradient written
    infeasible,  ///< f was called and gave a non-finite result; nothing written
    refused,     ///< f was not called (budget spent or stop requested); nothing written
  };
  enum class StopReason { none, gradient_tolerance, max_evaluations, exception };

  /// Keeps a reference to f (which must outlive the tracker) and copies of bounds and options.
  EvaluationTracker(Objective& f, const Bounds& bounds, const OptimizerOptions& options);
  EvaluationTracker(const EvaluationTracker&) = delete;
  EvaluationTracker& operator=(const EvaluationTracker&) = delete;

  /// Evaluates f at x (dimension() entries). On `feasible`, writes *value and, if `gradient` is
  /// not null, gradient[0, n).
  Outcome evaluate(const double* x, double* value, double* gradient);

  /// Evaluates the start point; the result also answers the next evaluate() at bitwise the
  /// same x without calling f again.
  Outcome evaluate_start(const Eigen::VectorXd& x);

  /// evaluate_start(x), then: rethrows f's exception; returns infeasible_start for an
  /// infeasible x, the stop status if x already ends the run (gradient test passed, or
  /// max_evaluations is 1), and nullopt when the solver should run.
  std::optional<Status> start(const Eigen::VectorXd& x);

  /// The status a requested stop stands for: converged_gradient_tolerance or max_evaluations
  /// (nullopt for none or exception), with a sentence for the summary's message.
  std::optional<Status> stop_status() const;
  std::string stop_message() const;

  /// The stop status when it, not the solver, decided how the run ended: always after a
  /// gradient-test stop (the returned point passes it), and after a budget stop if the solver
  /// then met a refusal or ended by the forced stop itself (`solver_forced`: NLOPT_FORCED_STOP,
  /// Ceres USER_SUCCESS). nullopt: report the solver's own verdict.
  std::optional<Status> overriding_status(bool solver_forced) const;

  int dimension() const { return static_cast<int>(x_.size()); }
  StopReason stop_reason() const { return stop_reason_; }
  bool stop_requested() const { return stop_reason_ != StopReason::none; }
  int evaluations() const { return evaluations_; }
  /// Calls of evaluate() answered with `refused`. Once a stop is requested a solver may keep
  /// calling (NLopt's line search checks no stop); its verdict after a refusal is an artefact
  /// of the refusals, and the backends report the tracker's stop status instead.
  int refusals() const { return refusals_; }
  bool has_feasible() const { return has_feasible_; }
  double best_value() const { return best_value_; }
  const Eigen::VectorXd& best_x() const { return best_x_; }

  /// Rethrows the exception f threw, if it threw.
  void rethrow_if_failed() const;

  /// A summary of what was seen: the best point (or `fallback_x` if none was feasible), its
  /// value, gradient and optimality measure, the start value and the evaluation counts. The
  /// caller fills in optimizer, status, message, iterations and seconds.
  OptimizationSummary summary(const Eigen::VectorXd& fallback_x) const;

 private:
  Outcome call(double* value);
  void record(double value);

  Objective& f_;
  const Bounds bounds_;
  const OptimizerOptions options_;
  Eigen::VectorXd x_, g_;  // argument and gradient buffers handed to f
  int evaluations_ = 0;
  int infeasible_evaluations_ = 0;
  int refusals_ = 0;
  StopReason stop_reason_ = StopReason::none;
  std::exception_ptr exception_;

  bool has_feasible_ = false;
  double best_value_;
  double start_value_;
  Eigen::VectorXd best_x_, best_gradient_;

  bool cache_valid_ = false;
  Outcome cached_outcome_ = Outcome::refused;
  Eigen::VectorXd cached_x_, cached_gradient_;
};

}  // namespace ilosa::hyperopt
