#pragma once
// Stopping rules and L-BFGS settings shared by every optimiser backend. Each field says how
// nlopt-lbfgs and ceres-lbfgs apply it; docs/hyperopt.md has the full table.
#include <limits>

namespace ilosa::hyperopt {

struct OptimizerOptions {
  /// Upper limit on calls of Objective::evaluate in one minimisation, the start point included
  /// (NLopt maxeval; enforced by ilosa for Ceres). For GP training each call costs one O(n³)
  /// Cholesky factorisation, so this bounds the training time. Must be >= 1.
  int max_evaluations = 500;

  /// Stop when an iteration changes f by at most this fraction of |f| (NLopt ftol_rel, Ceres
  /// function_tolerance). Dimensionless, >= 0; 0 disables the test. For a negative log
  /// likelihood of a few hundred nats, 1e-10 means changes below ~1e-8 nats.
  double relative_function_tolerance = 1e-10;

  /// Stop when an iteration moves the parameters by at most this fraction of their norm
  /// (NLopt xtol_rel on x; Ceres parameter_tolerance on the unbounded variable z of the bound
  /// transform). Dimensionless, >= 0; 0 disables the test.
  double relative_parameter_tolerance = 1e-10;

  /// Stop at a point whose projected gradient max-norm ‖x − Π(x − ∇f)‖∞ is at most this
  /// (units of f per unit of x). ilosa checks it on every evaluation, for both backends, so it
  /// means the same thing for each. >= 0; 0 disables the test.
  double gradient_tolerance = 1e-8;

  /// In a multi-start, probe the box corner that the start's gradient points to before running
  /// the backend (bound_corner_probe.hpp): two evaluations instead of ~6 (NLopt) or ~30 (Ceres)
  /// when the optimum lies on the bounds, one extra evaluation otherwise.
  bool probe_bound_corner = true;

  /// Correction pairs kept by L-BFGS (NLopt vector_storage, Ceres max_lbfgs_rank). More pairs
  /// model curvature better at O(memory · n) cost per iteration. Must be in [1, 1000].
  int lbfgs_memory = 10;

  /// Wall-clock limit in seconds (NLopt maxtime, Ceres max_solver_time_in_seconds). Infinity
  /// disables it, the default: a finite limit makes results depend on the machine's speed.
  /// Must be > 0.
  double max_seconds = std::numeric_limits<double>::infinity();

  /// Throws InvalidInput naming the first field that breaks its rule and its value.
  void validate() const;
};

}  // namespace ilosa::hyperopt
