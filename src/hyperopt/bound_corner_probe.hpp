#pragma once
// A probe for optima that lie on the box's corner, run before a backend at each start.
//
// ILoSA's hyper-parameter bounds are tight: the likelihood optimum typically lies on several
// bounds at once (the reference replay's lies on all five). L-BFGS-B finds such a point in about
// two evaluations through its projected (Cauchy) step; NLopt's L-BFGS needs ~6 and Ceres's
// L-BFGS, which only sees the bounds through a logistic transform, ~30. The probe takes that
// first projected step to its end: from x0 with gradient g it evaluates the corner
//     x_c,i = upper_i if g_i < 0,  lower_i if g_i > 0,  x0_i if g_i = 0
// and, if f(x_c) < f(x0) and x_c meets the projected-gradient tolerance, x_c is the start's
// answer (status converged_gradient_tolerance). Otherwise the backend starts from the better of
// the two points. One extra evaluation where the optimum is elsewhere.
#include "hyperopt/bounds.hpp"
#include "hyperopt/objective.hpp"
#include "hyperopt/optimization_summary.hpp"
#include "hyperopt/optimizer.hpp"

namespace ilosa::hyperopt {

/// optimizer.minimize(f, bounds, x0), preceded by the corner probe when the options enable it.
OptimizationSummary minimize_with_corner_probe(const Optimizer& optimizer, Objective& f,
                                               const Bounds& bounds, const Eigen::VectorXd& x0);

}  // namespace ilosa::hyperopt
