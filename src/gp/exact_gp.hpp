#pragma once
// The exact GP regressor: a dense Cholesky of K + (noise + jitter) I, kept as the explicit
// inverse K⁻¹ (lower triangle) for the control loop.
//
// Why the inverse: a control step needs v = K⁻¹k* for both the variance k*ᵀv and the
// variance gradient −2 (∂k*/∂x)ᵀ v. With K⁻¹ that is one symmetric matrix-vector product
// reading the N²/2 stored entries once; with the Cholesky factor it is two triangular solves
// reading them twice, serially. The inverse also makes appends cheap: a new sample is the
// block (Schur-complement) update of K⁻¹, O(N²), whose pivot s = k(x,x) − kᵀK⁻¹k is exactly
// the square of the new diagonal entry the Cholesky row append would produce; if s is not
// safely positive, the whole matrix is refactorised with the jitter ladder.
//
// Usage:
//   ExactGp gp;
//   gp.fit(*kernels::make_kernel("ilosa"), X, Y);
//   auto p = gp.make_point_prediction();
//   gp.predict_point(x, p);            // allocation-free, p.mean, p.noisy_variance, ...
#include <memory>

#include "common/copyable_unique_ptr.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/regressor.hpp"

namespace ilosa::gp {

struct ExactGpOptions {
  /// Diagonal jitter ladder of the factorisation (ILoSA's reference adds 1e-10).
  JitterOptions jitter;
  /// The smallest accepted Schur pivot of an append, relative to k(x, x); below it the GP is
  /// refactorised from scratch instead. The pivot's round-off grows with cond(K), so a pivot
  /// near the jitter (a duplicate sample without noise) is not trusted.
  double append_pivot_tolerance = 1e-8;
  void validate() const;
};

class ExactGp final : public Regressor {
 public:
  explicit ExactGp(ExactGpOptions options = {});
  std::string name() const override { return "exact"; }
  std::unique_ptr<Regressor> clone() const override;

  void fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
           const Eigen::Ref<const Eigen::MatrixXd>& Y) override;
  void predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
               bool with_variance_gradient) const override;
  void predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                     PointPrediction& out) const override;
  double log_marginal_likelihood() const override;
  Eigen::VectorXd log_marginal_likelihood_gradient() const override;
  void append(const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& y) override;
  void add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) override;

  Eigen::Index size() const override { return n_; }
  Eigen::Index input_dimension() const override { return X_.cols(); }
  Eigen::Index output_dimension() const override { return Y_.cols(); }
  const kernels::Kernel& kernel() const override;
  Eigen::MatrixXd inputs() const override { return X_.topRows(n_); }
  Eigen::MatrixXd targets() const override { return Y_.topRows(n_); }

  /// Y += w eᵀ (w: N, e: P) in O(N²): α += (K⁻¹w) eᵀ with one symmetric matrix-vector
  /// product. Both of ILoSA's correction rules change the targets this way.
  void add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                               const Eigen::Ref<const Eigen::VectorXd>& e) override;
  /// The same change when the caller already has K⁻¹w (e.g. w ∝ k* of the last step, whose
  /// K⁻¹k* is last_point_weights()): O(N P), no matrix-vector product.
  bool has_point_weights() const override { return true; }
  bool has_dense_exact_likelihood() const override { return true; }
  void add_solved_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                      const Eigen::Ref<const Eigen::VectorXd>& K_inverse_w,
                                      const Eigen::Ref<const Eigen::VectorXd>& e) override;
  /// Y.row(i) += dy (P) in O(N P): α += K⁻¹[:, i] dy.
  void add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) override;
  /// (K + σ²I)⁻¹ k*: one symmetric matrix-vector product, O(N²).
  void mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                    Eigen::Ref<Eigen::VectorXd> out) const override;
  /// k* and K⁻¹k* of the last predict_point(): valid until the next call that changes the GP
  /// or predicts again (they live in the prediction workspace). The pseudo-inverse update rule
  /// needs K⁻¹k*, which the step computed anyway.
  Eigen::Ref<const Eigen::VectorXd> last_cross_covariance() const { return k_.head(n_); }
  Eigen::Ref<const Eigen::VectorXd> last_point_weights() const override { return v_.head(n_); }

  /// What the jitter ladder did at the last (re)factorisation.
  const FactorizationReport& factorization_report() const { return report_; }
  /// How many appends fell back to a full refactorisation.
  int refactorizations_on_append() const { return refactorizations_on_append_; }
  /// The variance a new observation adds: the kernel's noise plus the jitter.
  double observation_noise() const override { return kernel_->noise_variance() + report_.jitter; }

 private:
  ExactGp(const ExactGp&);  // for clone(): every member copies itself
  void ensure_capacity(Eigen::Index n);
  void refit_from_stored_data();

  ExactGpOptions options_;
  copyable_unique_ptr<kernels::Kernel> kernel_;
  FactorizationReport report_;
  int refactorizations_on_append_ = 0;
  Eigen::Index n_ = 0;
  // Storage with spare rows (capacity ≥ n_) so that appends rarely reallocate.
  Eigen::MatrixXd X_, Y_, alpha_;
  Eigen::MatrixXd K_inverse_;  // lower triangle of (K + noise I)⁻¹ in the top-left n_ × n_
  double log_determinant_ = 0;
  // Workspace of predict_point and append.
  mutable Eigen::VectorXd k_, v_;
  Eigen::VectorXd z_;  // workspace of the target updates
  mutable Eigen::MatrixXd dk_dx_;
};

/// Checks a training set: non-empty, matching rows, finite. Names the offending entry.
void validate_training_data(const Eigen::Ref<const Eigen::MatrixXd>& X,
                            const Eigen::Ref<const Eigen::MatrixXd>& Y);

}  // namespace ilosa::gp
