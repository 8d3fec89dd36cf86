#pragma once
// Titsias's variational sparse GP ("sparse-vfe"): M inducing inputs Z summarise the N samples.
//
//   Q = K_fu K_uu⁻¹ K_uf,   σ² = the kernel's white noise (must be > 0)
//   bound F = log N(Y | 0, Q + σ² I) − P/(2σ²) tr(K_ff − Q)        (≤ the exact log p(Y))
//   μ(x) = k_uᵀ β,          β = Σ⁻¹ K_uf Y / σ²,   Σ = K_uu + K_uf K_fu / σ²
//   Σ(x) = k(x,x) − k_uᵀ C k_u,   C = K_uu⁻¹ − Σ⁻¹,   ∇Σ(x) = −2 (∂k_u/∂x)ᵀ C k_u
//
// Numerically stable whitened form (as in GPflow's SGPR): K_uu + jitter = L Lᵀ,
// A = L⁻¹ K_uf / σ, B = I + A Aᵀ (eigenvalues ≥ 1, so B⁻¹ is stored explicitly and safely),
// w = A Y / σ, and F = −NP/2 log 2πσ² − P/2 log det B − ‖Y‖²/(2σ²) + ½ tr(wᵀ B⁻¹ w)
// − P/(2σ²)(N k(x,x) − σ² tr A Aᵀ). The data enter only through A Aᵀ, w, ‖Y‖² and N, so an
// append is a rank-one update of them (Sherman–Morrison on B⁻¹, O(M²)) and a target correction
// is one pass K_uf dY (O(N M)); nothing is refitted from scratch. A control step costs one
// k_u (M kernel values and gradients) and one symmetric M × M product: O(M²).
//
// The gradient of F with respect to log θ is exact (docs/sparse-gp.md derives it): weights
// W_uf = (K_uu⁻¹K_uf α) αᵀ + (P/σ²) C K_uf and W_uu = −½ (K_uu⁻¹K_uf α)(…)ᵀ + (P/2)(C − L⁻ᵀAAᵀL⁻¹)
// with α = (Y − K_fu β)/σ², contracted with ∂K_uf through Kernel::contract_cross_gradients chunk
// by chunk and with ∂K_uu through contract_gram_gradients, plus the noise and prior-variance terms.
// ∂F/∂Z (inducing_inputs_gradient) contracts the same weights with the input gradients ∂k(z_u,
// ·)/∂z_u.
//
//   SparseVfe gp({.inducing = 256});
//   gp.fit(*kernels::make_kernel("ilosa"), X, Y);   // Z chosen by options.selection
#include <memory>
#include <string>

#include "common/copyable_unique_ptr.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/regressor.hpp"

namespace ilosa::gp {

struct SparseVfeOptions {
  /// M, the number of inducing inputs chosen from the data (capped at N).
  Eigen::Index inducing = 256;
  /// How they are chosen: "subsample" (evenly along the demonstrations) or "greedy-variance"
  /// (gp/sparse_inducing.hpp).
  std::string selection = "subsample";
  /// If non-empty (M × D), these inducing inputs are used and `inducing`/`selection` ignored.
  Eigen::MatrixXd inducing_inputs;
  /// Jitter ladder of the K_uu factorisation.
  JitterOptions jitter;
  /// Rows of X processed at once by fit and the gradient (bounds the scratch memory to
  /// O(chunk · M)).
  Eigen::Index chunk_rows = 512;
  /// Threads of the O(N M²) passes of fit() and log_marginal_likelihood_gradient() (each calls
  /// BLAS, so the BLAS library should be single-threaded: set_blas_threads(1)). The result does
  /// not depend on it: the chunks are summed in a fixed order (docs/sparse-gp.md).
  int threads = 1;
  void validate() const;
};

class SparseVfe final : public Regressor {
 public:
  explicit SparseVfe(SparseVfeOptions options = {});
  std::string name() const override { return "sparse-vfe"; }
  std::unique_ptr<Regressor> clone() const override;

  void fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
           const Eigen::Ref<const Eigen::MatrixXd>& Y) override;
  void predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
               bool with_variance_gradient) const override;
  void predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                     PointPrediction& out) const override;
  /// The variational bound F (≤ the exact log marginal likelihood; equal when Z = X).
  double log_marginal_likelihood() const override;
  /// ∂F/∂ log θ, in the order of kernel().log_hyperparameters().
  Eigen::VectorXd log_marginal_likelihood_gradient() const override;
  /// ∂F/∂Z (M × D), the bound's gradient with respect to the inducing inputs (stationary
  /// kernels). The trainer keeps Z fixed; this is for callers that optimise Z themselves.
  Eigen::MatrixXd inducing_inputs_gradient() const;
  void append(const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& y) override;
  void add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) override;
  /// w += L⁻¹ K_uf w_vec εᵀ/σ²: one O(NM) pass.
  void add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                               const Eigen::Ref<const Eigen::VectorXd>& e) override;
  /// w += L⁻¹ k_u(x_i) dyᵀ/σ²: O(M²).
  void add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) override;
  /// c = K_fu Σ⁻¹ k_u(x)/σ² = K_fu L⁻ᵀ B⁻¹ L⁻¹ k_u(x)/σ² (O(NM)).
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
  Eigen::MatrixXd inducing_inputs() const override { return Z_; }
  bool uses_inducing_inputs() const override { return true; }
  /// What the jitter ladder did when factorising K_uu.
  const FactorizationReport& factorization_report() const { return report_; }

 private:
  SparseVfe(const SparseVfe&);  // for clone(): every member copies itself
  void ensure_capacity(Eigen::Index n);
  /// K_uf · M_ (M × P) for an N × P right-hand side, in chunks.
  Eigen::MatrixXd cross_times(const Eigen::Ref<const Eigen::MatrixXd>& R) const;
  /// β and C from L, B⁻¹ and w.
  void update_predictor();
  /// β alone, after w changed.
  void update_beta();
  /// The shared parts of both gradients: V α = K_uu⁻¹ K_uf α, which equals β (docs/sparse-gp.md),
  /// and W_uu.
  struct GradientWeights {
    Eigen::MatrixXd V_alpha, W_uu;
    Eigen::MatrixXd C;  // C_ as a full symmetric matrix
  };
  GradientWeights gradient_weights() const;
  /// For the rows [start, start + rows) of X, given their K_fu block: α = (Y − K_fu β)/σ² and
  /// W_uf = (Vα) αᵀ + (P/σ²) C K_uf.
  void cross_weights(const GradientWeights& g, Eigen::Index start, Eigen::Index rows,
                     const Eigen::MatrixXd& Kfu, Eigen::MatrixXd& alpha,
                     Eigen::MatrixXd& W_uf) const;

  SparseVfeOptions options_;
  copyable_unique_ptr<kernels::Kernel> kernel_;
  FactorizationReport report_;
  Eigen::Index n_ = 0;
  Eigen::MatrixXd X_, Y_;  // data with spare rows for appends
  Eigen::MatrixXd Z_;      // M × D
  Eigen::MatrixXd L_;      // lower Cholesky factor of K_uu + jitter
  double noise_ = 0;       // σ²
  // A Aᵀ, B⁻¹ and C are symmetric; only their lower triangles are kept up to date (an append
  // updates those alone).
  Eigen::MatrixXd AAt_;  // A Aᵀ without the pending columns
  static constexpr Eigen::Index kPendingColumns = 32;
  Eigen::MatrixXd pending_;  // M × kPendingColumns: appended columns a not yet in AAt_
  Eigen::Index pending_count_ = 0;
  Eigen::MatrixXd B_inverse_;  // (I + A Aᵀ)⁻¹
  double log_det_B_ = 0;
  Eigen::MatrixXd w_;     // A Y / σ, M × P
  double y_squared_ = 0;  // ‖Y‖²_F
  double trace_AAt_ = 0;
  Eigen::MatrixXd beta_;  // M × P
  Eigen::MatrixXd C_;     // K_uu⁻¹ − Σ⁻¹
  // Workspace of predict_point and append.
  mutable Eigen::VectorXd k_, v_, u_;
  Eigen::RowVectorXd beta_step_;  // P
  mutable Eigen::MatrixXd dk_dx_;
};

}  // namespace ilosa::gp
