#pragma once
// Snelson & Ghahramani's FITC sparse GP ("sparse-fitc"): M inducing inputs Z and the exact prior
// variance on the diagonal,
//   K ≈ Q + Λ,   Q = K_fu K_uu⁻¹ K_uf,   Λ = diag(k(x,x) − Q_ff) + σ² I,
//   objective = log N(Y | 0, Q + Λ)  (the FITC marginal likelihood, not a bound).
// Whitened and stable like sparse-vfe (gp/inducing_posterior.hpp): K_uu + jitter = L Lᵀ,
// v_f = L⁻¹ k_u(x_f), λ_f = k(x,x) − ‖v_f‖² + σ², a_f = v_f/√λ_f, B = I + A Aᵀ, w = Σ_f v_f
// y_fᵀ/λ_f:
//   log p = −NP/2 log 2π − P/2 (log det B + Σ log λ_f) − ½ (Σ ‖y_f‖²/λ_f − tr(wᵀ B⁻¹ w)).
// Prediction is the shared inducing posterior (β = L⁻ᵀB⁻¹w, C = L⁻ᵀ(I − B⁻¹)L⁻¹), O(M²) per
// point; an append adds one column (O(M²)); a target correction updates w (one O(NM) pass, a
// single row O(M²)). The gradient with respect to log θ is exact (docs/sparse-gp.md derives it).
#include <memory>
#include <string>

#include "common/copyable_unique_ptr.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/inducing_posterior.hpp"
#include "gp/regressor.hpp"
#include "gp/sparse_vfe.hpp"

namespace ilosa::gp {

/// FITC takes the inducing-point options of sparse-vfe (M, selection, Z, jitter, chunk rows).
using SparseFitcOptions = SparseVfeOptions;

class SparseFitc final : public Regressor {
 public:
  explicit SparseFitc(SparseFitcOptions options = {});
  std::string name() const override { return "sparse-fitc"; }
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
  void add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                               const Eigen::Ref<const Eigen::VectorXd>& e) override;
  void add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) override;
  /// c with μ(x) = cᵀY: c_f = k_fᵀ L⁻ᵀ B⁻¹ L⁻¹ k_u(x) / λ_f (O(NM)).
  void mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                    Eigen::Ref<Eigen::VectorXd> out) const override;
  double observation_noise() const override { return noise_; }

  Eigen::Index size() const override { return n_; }
  Eigen::Index input_dimension() const override { return X_.cols(); }
  Eigen::Index output_dimension() const override { return Y_.cols(); }
  const kernels::Kernel& kernel() const override;
  Eigen::MatrixXd inputs() const override { return X_.topRows(n_); }
  Eigen::MatrixXd targets() const override { return Y_.topRows(n_); }

  /// The M × D inducing inputs in use.
  Eigen::MatrixXd inducing_inputs() const override { return post_.Z; }
  bool uses_inducing_inputs() const override { return true; }
  /// λ_f = k(x,x) − Q_ff + σ² of every sample.
  Eigen::VectorXd per_sample_variance() const { return lambda_.head(n_); }
  const FactorizationReport& factorization_report() const { return report_; }

 private:
  SparseFitc(const SparseFitc&);  // for clone(): every member copies itself
  void ensure_capacity(Eigen::Index n);
  /// Whitened V = L⁻¹ K_uf for rows [start, start + rows) of X (M × rows).
  void whitened_cross(Eigen::Index start, Eigen::Index rows, Eigen::MatrixXd& Kfu,
                      Eigen::MatrixXd& V) const;
  /// Σ ‖y_f‖²/λ_f over the current targets.
  void recompute_target_energy();

  SparseFitcOptions options_;
  copyable_unique_ptr<kernels::Kernel> kernel_;
  FactorizationReport report_;
  Eigen::Index n_ = 0;
  Eigen::MatrixXd X_, Y_;   // data with spare rows for appends
  Eigen::VectorXd lambda_;  // λ_f, with the same spare rows
  double noise_ = 0;        // σ²
  double sum_log_lambda_ = 0;
  double target_energy_ = 0;  // Σ ‖y_f‖²/λ_f
  InducingPosterior post_;
};

}  // namespace ilosa::gp
