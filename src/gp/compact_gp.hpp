#pragma once
// The compact regressor ("compact"): an exact GP whose kernel has compact support (a Wendland
// leaf, optionally times const, plus white noise), so that K + σ²I is sparse. A uniform grid
// (gp/neighbour_grid.hpp) finds the pairs inside the support; SuiteSparse CHOLMOD factorises
// P(K + σ²I + jitter)Pᵀ = L Lᵀ (supernodal, fill-reducing ordering). Then
//   log p(Y) = −½ tr(Yᵀα) − P/2 log det K − NP/2 log 2π,  α = K⁻¹Y,  log det from L's diagonal;
//   mean μ(x) = Σ_{j near x} k(x, x_j) α_j: only the neighbours of x (k vanishes elsewhere);
//   variance: a LOCAL approximation, the exact posterior given only the samples S within the
//     support of x: Σ_S(x) = k(x,x) − k_Sᵀ (K_SS + σ²I)⁻¹ k_S (a dense |S|×|S| Cholesky per step,
//     allocation-free). It is ≥ the exact variance (less data); tests/gp/compact_gp_test.cpp
//     bounds the difference. ∇Σ_S = −2 (∂k_S/∂x)ᵀ (K_SS + σ²I)⁻¹ k_S.
//   θ-gradient: ½ Σ_ij (ααᵀ − P K⁻¹)_ij ∂K_ij over the sparse pattern; the data term is exact,
//     the trace term tr(K⁻¹∂K) is a seeded Hutchinson estimate with Rademacher probes,
//     (1/S) Σ_s u_sᵀ ∂K z_s with u_s = K⁻¹z_s (one multi-column solve). Unbiased; its standard
//     deviation is √(2 Σ_{i≠j} A_ij² / S) with A = sym(K⁻¹∂K), which the tests check.
// Appending a sample rebuilds and refactorises (CHOLMOD cannot add a row to a supernodal factor);
// target corrections are solves with the existing factor.
#include <memory>
#include <string>
#include <vector>

#include "common/copyable_unique_ptr.hpp"
#include "gp/neighbour_grid.hpp"
#include "gp/regressor.hpp"

namespace ilosa::gp {

struct CompactGpOptions {
  /// Added to the diagonal of K + σ²I before factorising (as the exact GP's first jitter).
  double jitter = 1e-10;
  /// Rademacher probes of the trace estimate in the θ-gradient.
  int trace_probes = 64;
  /// Seed of the probes: the same seed gives the same gradient.
  std::uint64_t seed = 1;
  void validate() const;
};

class CompactGp final : public Regressor {
 public:
  explicit CompactGp(CompactGpOptions options = {});
  ~CompactGp() override;
  std::string name() const override { return "compact"; }
  std::unique_ptr<Regressor> clone() const override;

  void fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
           const Eigen::Ref<const Eigen::MatrixXd>& Y) override;
  void predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
               bool with_variance_gradient) const override;
  void predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                     PointPrediction& out) const override;
  double log_marginal_likelihood() const override;
  /// Data term exact, trace term a seeded stochastic estimate (see above).
  Eigen::VectorXd log_marginal_likelihood_gradient() const override;
  void append(const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& y) override;
  void add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) override;
  void add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                               const Eigen::Ref<const Eigen::VectorXd>& e) override;
  void add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) override;
  /// K⁻¹ k*: one solve with the factor (O(nnz L)).
  void mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                    Eigen::Ref<Eigen::VectorXd> out) const override;
  double observation_noise() const override;

  Eigen::Index size() const override { return X_.rows(); }
  Eigen::Index input_dimension() const override { return X_.cols(); }
  Eigen::Index output_dimension() const override { return Y_.cols(); }
  const kernels::Kernel& kernel() const override;
  Eigen::MatrixXd inputs() const override { return X_; }
  Eigen::MatrixXd targets() const override { return Y_; }

  /// Stored entries of the lower triangle of K, and of the factor L.
  long kernel_nonzeros() const { return kernel_nonzeros_; }
  long factor_nonzeros() const;

 private:
  struct Cholmod;
  CompactGp(const CompactGp&);  // for clone(): every member copies itself
  void factorise();
  /// K⁻¹ B for an N × P right-hand side.
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& B) const;

  CompactGpOptions options_;
  copyable_unique_ptr<kernels::Kernel> kernel_;
  Eigen::VectorXd support_scale_;
  Eigen::MatrixXd X_, Y_, alpha_;
  NeighbourGrid grid_;
  copyable_unique_ptr<Cholmod> cholmod_;
  double log_determinant_ = 0;
  long kernel_nonzeros_ = 0;
  // Workspace of predict_point (grown, never shrunk).
  mutable std::vector<Eigen::Index> neighbours_;
  mutable Eigen::MatrixXd local_X_, local_K_, local_dk_;
  mutable Eigen::VectorXd local_k_, local_v_;
};

/// The per-dimension support scales of a compactly supported kernel (its Wendland length scales):
/// k(a, b) = 0 when Σ_d ((a_d − b_d)/s_d)² ≥ 1. Throws InvalidInput naming the kernel when it has
/// no compact support (e.g. an rbf or a const term in a sum).
Eigen::VectorXd compact_support_scales(const kernels::Kernel& kernel, int dimension);

}  // namespace ilosa::gp
