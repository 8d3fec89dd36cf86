#pragma once
// The weights A(ξ, x)ᵀ = (K + σn² I)⁻¹ k*(ξ, x) of the posterior mean μ(x) = A y (Eq. 2), which
// the pseudo-inverse rule (Eq. 4) needs and the gp::Regressor interface does not expose.
// Kept as the explicit inverse (lower triangle) with the same block (Schur-complement) append
// as the exact GP, so one weight vector is one symmetric matrix-vector product.
#include <memory>

#include <Eigen/Core>

#include "kernels/kernel.hpp"

namespace ilosa::learners {

class PosteriorWeights {
 public:
  /// (K(X, X) + jitter I)⁻¹ for the kernel's gram (white noise included) and the GP's jitter.
  void compute(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
               double jitter);
  /// Grows the inverse by the sample x (X is the database *before* x is added).
  void append(const Eigen::Ref<const Eigen::MatrixXd>& X,
              const Eigen::Ref<const Eigen::VectorXd>& x);
  /// weights = (K + σn² I)⁻¹ k for a cross-covariance vector k (size N). Allocates nothing.
  void weights(const Eigen::Ref<const Eigen::VectorXd>& k, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::Index size() const { return n_; }

 private:
  std::unique_ptr<kernels::Kernel> kernel_;
  double jitter_ = 0;
  Eigen::Index n_ = 0;
  Eigen::MatrixXd inverse_;  // lower triangle, capacity ≥ n_
  Eigen::VectorXd k_, b_;
};

}  // namespace ilosa::learners
