#pragma once
// The box lower ≤ x ≤ upper that every optimiser keeps its iterates in.
//
// For GP training the box is in log-hyper-parameter space, so it is finite by construction
// (e.g. log 1e-3 ≤ log ℓ ≤ log 1e3); infinite bounds are rejected because the multi-start draws
// uniform points from the box and the Ceres backend maps the box onto R^n.
#include <Eigen/Core>

namespace ilosa::hyperopt {

struct Bounds {
  Eigen::VectorXd lower;  ///< finite, one entry per parameter
  Eigen::VectorXd upper;  ///< finite, upper[i] > lower[i]

  int dimension() const { return static_cast<int>(lower.size()); }

  /// Throws InvalidInput naming the entry and its values unless both vectors are non-empty, of
  /// equal size, finite and lower[i] < upper[i] for every i.
  void validate() const;

  /// Throws InvalidInput (naming `what`, the entry and the value) unless x has dimension()
  /// entries, all finite and inside [lower, upper]. Call validate() first.
  void require_inside(const Eigen::VectorXd& x, const char* what) const;

  /// Whether lower ≤ x ≤ upper entry-wise (x of the right size).
  bool contains(const Eigen::VectorXd& x) const;

  /// x clamped into the box, entry-wise.
  Eigen::VectorXd clamp(const Eigen::VectorXd& x) const;

  /// Max-norm of the projected gradient, ‖x − Π(x − g)‖∞ with Π the projection onto the box:
  /// the first-order optimality measure for a box (zero at a KKT point). It equals ‖g‖∞ inside
  /// the box and ignores components that push against an active bound.
  double projected_gradient_norm(const Eigen::VectorXd& x, const Eigen::VectorXd& g) const;
};

}  // namespace ilosa::hyperopt
