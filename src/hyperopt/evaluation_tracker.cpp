#include "hyperopt/evaluation_tracker.hpp"

#include <cmath>
#include <limits>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

EvaluationTracker::EvaluationTracker(Objective& f, const Bounds& bounds,
                                     const OptimizerOptions& options)
    : f_(f),
      bounds_(bounds),
      options_(options),
      x_(bounds.dimension()),
      g_(bounds.dimension()),
      best_value_(kInf),
      start_value_(kInf) {}

EvaluationTracker::Outcome EvaluationTracker::call(double* value) {
  if (stop_requested()) return Outcome::refused;
  ++evaluations_;
  const Eigen::Index n = x_.size();
  // NaN marks entries f forgot to write: they make the point infeasible instead of leaking
  // stale numbers from the previous call.
  g_.setConstant(std::numeric_limits<double>::quiet_NaN());
  double f = kInf;
  try {
    f = f_.evaluate(x_, g_);
    require(g_.size() == n, "Objective::evaluate resized the gradient from ", n, " to ", g_.size(),
            " entries; it must write into the vector it is given");
  } catch (...) {
    // Kept for rethrow_if_failed(): unwinding through the solver's C or C++ frames is not safe.
    exception_ = std::current_exception();
    stop_reason_ = StopReason::exception;
    return Outcome::refused;
  }
  const bool feasible = std::isfinite(f) && g_.allFinite();
  if (!feasible) {
    ++infeasible_evaluations_;
  } else {
    record(f);
    *value = f;
  }
  if (!stop_requested() && evaluations_ >= options_.max_evaluations) {
    stop_reason_ = StopReason::max_evaluations;
  }
  return feasible ? Outcome::feasible : Outcome::infeasible;
}

void EvaluationTracker::record(double value) {
  if (has_feasible_ && !(value < best_value_)) return;
  has_feasible_ = true;
  best_value_ = value;
  best_x_ = x_;
  best_gradient_ = g_;
  if (options_.gradient_tolerance > 0 &&
      bounds_.projected_gradient_norm(best_x_, best_gradient_) <= options_.gradient_tolerance) {
    stop_reason_ = StopReason::gradient_tolerance;
  }
}

EvaluationTracker::Outcome EvaluationTracker::evaluate(const double* x, double* value,
                                                       double* gradient) {
  const Eigen::Index n = x_.size();
  const Eigen::Map<const Eigen::VectorXd> x_in(x, n);
  if (cache_valid_) {
    cache_valid_ = false;
    if (x_in == cached_x_) {
      if (cached_outcome_ == Outcome::feasible) {
        *value = start_value_;
        if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = cached_gradient_;
      }
      return cached_outcome_;
    }
  }
  x_ = x_in;
  double f = kInf;
  const Outcome outcome = call(&f);
  if (outcome == Outcome::refused) ++refusals_;
  if (outcome == Outcome::feasible) {
    *value = f;
    if (gradient != nullptr) Eigen::Map<Eigen::VectorXd>(gradient, n) = g_;
  }
  return outcome;
}

EvaluationTracker::Outcome EvaluationTracker::evaluate_start(const Eigen::VectorXd& x) {
  ILOSA_DEMAND(x.size() == x_.size() && evaluations_ == 0);
  x_ = x;
  double f = kInf;
  const Outcome outcome = call(&f);
  if (outcome == Outcome::feasible) start_value_ = f;
  cache_valid_ = outcome != Outcome::refused;
  cached_outcome_ = outcome;
  cached_x_ = x;
  cached_gradient_ = g_;
  return outcome;
}

std::optional<Status> EvaluationTracker::start(const Eigen::VectorXd& x) {
  const Outcome outcome = evaluate_start(x);
  rethrow_if_failed();
  if (outcome == Outcome::infeasible) return Status::infeasible_start;
  return stop_status();
}

std::optional<Status> EvaluationTracker::stop_status() const {
  switch (stop_reason_) {
    case StopReason::gradient_tolerance:
      return Status::converged_gradient_tolerance;
    case StopReason::max_evaluations:
      return Status::max_evaluations;
    case StopReason::none:
    case StopReason::exception:
      break;
  }
  return std::nullopt;
}

std::optional<Status> EvaluationTracker::overriding_status(bool solver_forced) const {
  if (stop_reason_ == StopReason::gradient_tolerance) return stop_status();
  if (stop_reason_ == StopReason::max_evaluations && (solver_forced || refusals_ > 0)) {
    return stop_status();
  }
  return std::nullopt;
}

std::string EvaluationTracker::stop_message() const {
  switch (stop_reason_) {
    case StopReason::gradient_tolerance:
      return detail::concat("ilosa: projected gradient norm ",
                            bounds_.projected_gradient_norm(best_x_, best_gradient_),
                            " <= gradient_tolerance ", options_.gradient_tolerance);
    case StopReason::max_evaluations:
      return detail::concat("ilosa: max_evaluations ", options_.max_evaluations, " spent");
    case StopReason::exception:
      return "ilosa: the objective threw";
    case StopReason::none:
      break;
  }
  return {};
}

void EvaluationTracker::rethrow_if_failed() const {
  if (exception_) std::rethrow_exception(exception_);
}

OptimizationSummary EvaluationTracker::summary(const Eigen::VectorXd& fallback_x) const {
  OptimizationSummary s;
  s.initial_value = start_value_;
  s.evaluations = evaluations_;
  s.infeasible_evaluations = infeasible_evaluations_;
  if (has_feasible_) {
    s.x = best_x_;
    s.value = best_value_;
    s.gradient = best_gradient_;
    s.projected_gradient_norm = bounds_.projected_gradient_norm(best_x_, best_gradient_);
  } else {
    s.x = fallback_x;
  }
  return s;
}

}  // namespace ilosa::hyperopt
