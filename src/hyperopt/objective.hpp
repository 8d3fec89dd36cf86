#pragma once
// The function an optimiser minimises: f(x) and its gradient ∇f(x).
//
// Extension point (docs/hyperopt.md): derive from Objective, implement dimension() and
// evaluate(). For GP training, x is the vector of log-hyper-parameters and f is the negative log
// marginal likelihood.
//
// Contract of evaluate():
//  * `gradient` arrives sized dimension(); write every entry and do not resize it.
//  * Return +infinity for an infeasible point (e.g. a Cholesky factorisation that failed); the
//    gradient is then ignored. The optimisers treat *any* non-finite value (NaN, ±inf) or a
//    finite value with a non-finite gradient entry the same way, as an infeasible point.
//  * The result must depend on x only, so that runs are reproducible.
//  * Exceptions propagate out of Optimizer::minimize unchanged (the solver is stopped cleanly
//    first).
//  * One instance need not be thread-safe: the multi-start creates one Objective per start
//    through a factory.
#include <Eigen/Core>

namespace ilosa::hyperopt {

class Objective {
 public:
  Objective() = default;
  Objective(const Objective&) = delete;
  Objective& operator=(const Objective&) = delete;
  virtual ~Objective() = default;

  /// Number of parameters n (> 0).
  virtual int dimension() const = 0;

  /// Returns f(x) and writes ∇f(x) into `gradient` (size n); +infinity if x is infeasible.
  virtual double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) = 0;
};

}  // namespace ilosa::hyperopt
