#pragma once
// Why a minimisation stopped, in words shared by configs, the CLI and reports.
// Every NLopt result code and every Ceres termination maps onto one of these
// (docs/hyperopt.md, "Statuses").
#include <iosfwd>
#include <string>
#include <vector>

namespace ilosa::hyperopt {

enum class Status {
  /// An iteration changed f by no more than relative_function_tolerance · |f|.
  converged_function_tolerance,
  /// An iteration moved the parameters by no more than relative_parameter_tolerance · |x|.
  converged_parameter_tolerance,
  /// The projected gradient max-norm fell to gradient_tolerance.
  converged_gradient_tolerance,
  /// The solver reported success without naming the test (NLOPT_SUCCESS, NLOPT_STOPVAL_REACHED).
  converged,
  /// max_evaluations calls of the objective were spent.
  max_evaluations,
  /// max_seconds of wall-clock time were spent.
  max_time,
  /// Rounding errors stopped progress (NLOPT_ROUNDOFF_LIMITED); the point is usually useful.
  roundoff_limited,
  /// The line search found no acceptable step (Ceres FAILURE); the best point seen is kept.
  line_search_failed,
  /// The objective is not finite at the start point, so there was nothing to descend from.
  infeasible_start,
  /// The solver was stopped from outside for no reason ilosa knows (NLOPT_FORCED_STOP).
  forced_stop,
  /// Generic solver failure (NLOPT_FAILURE, NLOPT_OUT_OF_MEMORY, an unknown code).
  failure,
  /// The solver rejected its arguments (NLOPT_INVALID_ARGS); ilosa validates first, so this
  /// signals a bug in the backend glue.
  invalid_input,
};

/// Every status, in declaration order.
const std::vector<Status>& all_statuses();

/// The status's name, e.g. "converged_function_tolerance" (the enumerator's spelling).
std::string to_string(Status status);

/// Writes to_string(status), so that logs and test failures show the name.
std::ostream& operator<<(std::ostream& out, Status status);

/// Inverse of to_string; throws InvalidInput listing the known names for anything else.
Status status_from_string(const std::string& name);

/// Whether the status is one of the converged_* kinds or `converged`.
bool is_converged(Status status);

/// Whether a point returned with this status may be used as a result: converged kinds, budget
/// limits (max_evaluations, max_time) and "no further progress" stops (roundoff_limited,
/// line_search_failed). OptimizationSummary::usable() also requires a finite value.
bool is_usable(Status status);

}  // namespace ilosa::hyperopt
