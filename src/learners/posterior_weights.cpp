#include "learners/posterior_weights.hpp"

#include "common/errors.hpp"
#include "gp/dense_cholesky.hpp"

namespace ilosa::learners {

void PosteriorWeights::compute(const kernels::Kernel& kernel,
                               const Eigen::Ref<const Eigen::MatrixXd>& X, double jitter) {
  kernel_ = kernel.clone();
  jitter_ = jitter;
  n_ = X.rows();
  Eigen::MatrixXd K;
  kernel_->gram(X, K);
  gp::JitterOptions once;
  once.initial_jitter = jitter;
  once.max_attempts = 1;
  Eigen::MatrixXd L;
  gp::factorize_with_jitter(K, once, L);
  gp::inverse_from_cholesky_in_place(L.data(), static_cast<int>(n_), static_cast<int>(n_));
  inverse_.resize(std::max<Eigen::Index>(2 * n_, 16), std::max<Eigen::Index>(2 * n_, 16));
  inverse_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>() = L.triangularView<Eigen::Lower>();
  k_.resize(inverse_.rows());
  b_.resize(inverse_.rows());
}

void PosteriorWeights::append(const Eigen::Ref<const Eigen::MatrixXd>& X,
                              const Eigen::Ref<const Eigen::VectorXd>& x) {
  ILOSA_DEMAND(kernel_ != nullptr && X.rows() == n_);
  if (n_ + 1 > inverse_.rows()) {
    const Eigen::Index grown = 2 * (n_ + 1);
    Eigen::MatrixXd bigger(grown, grown);
    bigger.topLeftCorner(n_, n_) = inverse_.topLeftCorner(n_, n_);
    inverse_.swap(bigger);
    k_.resize(grown);
    b_.resize(grown);
  }
  auto k = k_.head(n_);
  auto b = b_.head(n_);
  kernel_->cross_point(x, X, k, nullptr);
  weights(k, b);
  const double pivot = kernel_->prior_variance() + kernel_->noise_variance() + jitter_ - k.dot(b);
  const double k_self = kernel_->prior_variance() + kernel_->noise_variance() + jitter_;
  if (!(pivot > 1e-8 * k_self)) {  // the exact GP's append_pivot_tolerance
    // Nearly a duplicate without noise: recompute from scratch (throws if not factorisable).
    Eigen::MatrixXd grown(n_ + 1, X.cols());
    grown.topRows(n_) = X;
    grown.row(n_) = x.transpose();
    compute(*kernel_, grown, jitter_);
    return;
  }
  // [K k; kᵀ κ]⁻¹ = [K⁻¹ + b bᵀ/s, −b/s; −bᵀ/s, 1/s], b = K⁻¹k, s the Schur pivot.
  inverse_.topLeftCorner(n_, n_).selfadjointView<Eigen::Lower>().rankUpdate(b, 1.0 / pivot);
  inverse_.row(n_).head(n_) = -b.transpose() / pivot;
  inverse_(n_, n_) = 1.0 / pivot;
  ++n_;
}

void PosteriorWeights::weights(const Eigen::Ref<const Eigen::VectorXd>& k,
                               Eigen::Ref<Eigen::VectorXd> out) const {
  ILOSA_DEMAND(k.size() == n_ && out.size() == n_);
  gp::symmetric_matrix_vector(inverse_.data(), static_cast<int>(n_),
                              static_cast<int>(inverse_.outerStride()), k.data(), out.data());
}

}  // namespace ilosa::learners
