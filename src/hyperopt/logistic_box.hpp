#pragma once
// A smooth bijection between R^n and the open box (l, u), used by backends without native
// bounds (ceres-lbfgs) to run an unconstrained solver on z and evaluate f at x(z):
//
//   x_i = l_i + (u_i − l_i) σ(z_i),      σ(z) = 1 / (1 + e^−z),
//   dx_i/dz_i = (u_i − l_i) σ(z_i) (1 − σ(z_i)),
//   z_i = log((x_i − l_i) / (u_i − x_i))                 (the inverse, the logit),
//
// so ∂f/∂z_i = ∂f/∂x_i · dx_i/dz_i (chain rule). Both are computed from σ(−|z|) = e^−|z| /
// (1 + e^−|z|), which never cancels: the derivative keeps its relative accuracy next to the
// bounds (σ(z)(1 − σ(z)) as written would lose 1 − σ(z) to rounding), and x is measured from
// the nearer bound. For |z| beyond ~37, x rounds onto the bound with a zero derivative: a
// minimum on a bound is approached until the gradient or function test stops the solver.
//
// The inverse cannot map a point on a bound (it would be z = ±∞), and a start next to a bound
// would have a vanishing derivative and stall the first steps; so from_box() first moves each
// coordinate at least kStartMargin · (u − l) inside the box. This is the one place where a value
// is changed without being asked (docs/hyperopt.md, "Bound transform").
#include <Eigen/Core>

#include "hyperopt/bounds.hpp"

namespace ilosa::hyperopt {

class LogisticBox {
 public:
  /// Fraction of the box width by which from_box() keeps a start away from each bound.
  static constexpr double kStartMargin = 1e-6;

  /// Keeps a copy of the (validated) bounds.
  explicit LogisticBox(const Bounds& bounds);

  int dimension() const { return static_cast<int>(lower_.size()); }

  /// x(z), inside [l, u].
  void to_box(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> x) const;
  Eigen::VectorXd to_box(const Eigen::Ref<const Eigen::VectorXd>& z) const;

  /// The diagonal of the Jacobian dx/dz at z.
  void derivative(const Eigen::Ref<const Eigen::VectorXd>& z,
                  Eigen::Ref<Eigen::VectorXd> dx_dz) const;
  Eigen::VectorXd derivative(const Eigen::Ref<const Eigen::VectorXd>& z) const;

  /// z(x) after moving x at least kStartMargin · (u − l) inside the box; x inside [l, u].
  Eigen::VectorXd from_box(const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  Eigen::VectorXd lower_, upper_, width_;
};

}  // namespace ilosa::hyperopt
