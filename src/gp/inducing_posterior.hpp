#pragma once
// The predictor shared by the inducing-point regressors (sparse-vfe, sparse-fitc). Both end in
// the same whitened form: K_uu + jitter = L Lᵀ, a matrix A whose column f is the whitened,
// scaled cross-covariance a_f = L⁻¹ k_u(x_f) / s_f (s_f = σ for VFE, √λ_f for FITC),
// B = I + A Aᵀ, w = Σ_f a_f y_fᵀ / s_f, and
//   β = L⁻ᵀ B⁻¹ w,   C = L⁻ᵀ (I − B⁻¹) L⁻¹,
//   μ(x) = k_uᵀ β,   Σ(x) = k(x,x) − k_uᵀ C k_u,   ∇Σ(x) = −2 (∂k_u/∂x)ᵀ C k_u,
//   mean weights c(x) with μ(x) = cᵀY:  c_f = a_fᵀ B⁻¹ L⁻¹ k_u / s_f.
// B's eigenvalues are ≥ 1, so B⁻¹ is stored explicitly without conditioning trouble. AAt,
// B_inverse and C are symmetric and only their lower triangles are kept up to date (an append
// updates those alone); readers use self-adjoint views or dsymv.
#include <Eigen/Core>

#include "gp/regressor.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::gp {

struct InducingPosterior {
  Eigen::MatrixXd Z;          ///< M × D inducing inputs
  Eigen::MatrixXd L;          ///< lower Cholesky factor of K_uu + jitter (strict upper zero)
  Eigen::MatrixXd AAt;        ///< A Aᵀ (lower triangle)
  Eigen::MatrixXd B_inverse;  ///< (I + A Aᵀ)⁻¹ (lower triangle)
  double log_det_B = 0;
  Eigen::MatrixXd w;     ///< M × P
  Eigen::MatrixXd beta;  ///< M × P
  Eigen::MatrixXd C;     ///< lower triangle
  // Workspace of the single-point paths (sized by size_workspace).
  mutable Eigen::VectorXd k, v, u;
  Eigen::VectorXd g;        // append_column's L⁻ᵀu
  Eigen::RowVectorXd step;  // append_column's change of β per unit of g (P)
  mutable Eigen::MatrixXd dk_dx;

  /// B⁻¹ and log det B from AAt; throws NumericalError if I + A Aᵀ is not positive definite.
  void factor_B(const char* who);
  /// β and C from L, B⁻¹ and w.
  void update_predictor();
  /// β alone (after w changed).
  void update_beta();
  void size_workspace(Eigen::Index dimension);
  /// Adds the column a (whitened and scaled, overwritten) with scaled target y/s: A Aᵀ, w, B⁻¹
  /// (Sherman–Morrison, denominator 1 + aᵀB⁻¹a ≥ 1), log det B, C and β, all O(M²), without
  /// allocating. `a` must not alias u or g.
  void append_column(Eigen::Ref<Eigen::VectorXd> a, const Eigen::Ref<const Eigen::VectorXd>& y_s);

  void predict_point(const kernels::Kernel& kernel, double noise,
                     const Eigen::Ref<const Eigen::VectorXd>& x, PointPrediction& out) const;
  void predict(const kernels::Kernel& kernel, double noise,
               const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
               bool with_variance_gradient) const;
  /// B⁻¹ L⁻¹ k_u(x) into `out` (M): the mean weights are c_f = a_fᵀ out / s_f.
  void whitened_weights(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> out) const;
};

}  // namespace ilosa::gp
