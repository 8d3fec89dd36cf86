#pragma once
// "ceres-lbfgs": Ceres Solver's GradientProblemSolver with an L-BFGS direction and a Wolfe line
// search, run on the unbounded variable z of the logistic bound transform x = l + (u − l) σ(z)
// (logistic_box.hpp). Only this backend's .cpp includes Ceres (linked privately).
//
// How Ceres's outcomes reach the summary (docs/hyperopt.md):
//  * An infeasible point (+inf, NaN) is reported to Ceres as a failed evaluation (Evaluate
//    returns false), on which its line search contracts the step.
//  * Every termination maps to a Status (status_from_ceres_termination); Ceres's logging is
//    silenced, so nothing is printed.
//  * The point returned is the best feasible point ilosa saw, mapped back to x.
//  * gradient_tolerance is ilosa's projected-gradient test in x (Ceres's own test, on z, is set
//    to 0, i.e. only an exactly zero gradient), applied through an iteration callback;
//    max_evaluations is enforced by ilosa: further calls are refused and the callback ends the
//    run at the next iteration boundary. An exception from the objective aborts the run and is
//    rethrown after Solve returns.
//  * relative_parameter_tolerance is applied by Ceres to steps in z, not in x.
#include <memory>
#include <string>

#include "hyperopt/optimizer.hpp"
#include "hyperopt/status.hpp"

namespace ilosa::hyperopt {

/// The registry name of this backend.
inline constexpr const char* kCeresLbfgsName = "ceres-lbfgs";

/// Builds the backend; options are validated (InvalidInput on a bad field).
std::unique_ptr<Optimizer> make_ceres_lbfgs(const OptimizerOptions& options = {});

/// The Status for a Ceres termination: `termination_type` is a ceres::TerminationType as an int
/// (so that this header needs no Ceres header) and `message` the summary's message, whose
/// first words name the convergence test. Unknown types map to Status::failure.
Status status_from_ceres_termination(int termination_type, const std::string& message);

}  // namespace ilosa::hyperopt
