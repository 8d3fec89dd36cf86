#pragma once
// "nlopt-lbfgs": NLopt's low-storage BFGS (NLOPT_LD_LBFGS, Luksan and Vlcek's code) with the box
// handled natively by NLopt. Only this backend's .cpp includes NLopt (linked privately).
//
// How NLopt's outcomes reach the summary (docs/hyperopt.md):
//  * Every nlopt_result code maps to a Status (status_from_nlopt_result); the C API is used, so
//    codes arrive as return values and nothing is thrown or printed by NLopt.
//  * The point returned is always the best feasible point ilosa saw, whatever NLopt ended on.
//  * Infeasible points reach NLopt as +inf with a zero gradient (a NaN from the objective is
//    turned into +inf first). Luksan's line search (PS1L01) switches to bisection whenever
//    f >= 1e20 and never accepts such a step, so it backs off towards the last accepted
//    point. Measured on the tests' problems, this beat a finite surrogate with a gradient
//    pointing back (Rosenbrock with +inf beyond |x| = 2.5: 27 evaluations instead of 50; a
//    wall of +inf across the optimum: 66 evaluations ending in line_search_failed instead of
//    the whole budget of 500).
//  * NLOPT_FAILURE from this algorithm means Luksan's line search failed (negative ITERM), so
//    it maps to line_search_failed: the best point is kept and usable.
//  * gradient_tolerance is ilosa's projected-gradient test (NLopt has none), applied through
//    nlopt_force_stop; an exception from the objective also force-stops NLopt and is rethrown
//    after nlopt_optimize returns.
#include <memory>

#include "hyperopt/optimizer.hpp"
#include "hyperopt/status.hpp"

namespace ilosa::hyperopt {

/// The registry name of this backend.
inline constexpr const char* kNloptLbfgsName = "nlopt-lbfgs";

/// Builds the backend; options are validated (InvalidInput on a bad field).
std::unique_ptr<Optimizer> make_nlopt_lbfgs(const OptimizerOptions& options = {});

/// The Status for an nlopt_result code returned by NLOPT_LD_LBFGS (an int so that this header
/// needs no NLopt header). Unknown codes map to Status::failure.
Status status_from_nlopt_result(int code);

}  // namespace ilosa::hyperopt
