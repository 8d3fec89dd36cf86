#include "gp/inducing_posterior.hpp"

#include <algorithm>

#include "common/errors.hpp"
#include "gp/dense_cholesky.hpp"

namespace ilosa::gp {

void InducingPosterior::factor_B(const char* who) {
  const Eigen::Index m = AAt.rows();
  Eigen::MatrixXd LB = AAt + Eigen::MatrixXd::Identity(m, m);
  if (!cholesky_in_place(LB.data(), static_cast<int>(m), static_cast<int>(m)))
    throw NumericalError(std::string(who) +
                         ": I + A Aᵀ is not positive definite (non-finite kernel?)");
  LB.triangularView<Eigen::StrictlyUpper>().setZero();
  log_det_B = log_determinant_from_cholesky(LB);
  inverse_from_cholesky_in_place(LB.data(), static_cast<int>(m), static_cast<int>(m));
  LB.triangularView<Eigen::StrictlyUpper>() = LB.transpose();
  B_inverse.swap(LB);
}

void InducingPosterior::update_beta() {
  beta.noalias() = B_inverse.selfadjointView<Eigen::Lower>() * w;
  L.triangularView<Eigen::Lower>().transpose().solveInPlace(beta);
}

void InducingPosterior::update_predictor() {
  const Eigen::Index m = Z.rows();
  update_beta();
  // C = L⁻ᵀ (I − B⁻¹) L⁻¹, symmetrised.
  Eigen::MatrixXd T = B_inverse.selfadjointView<Eigen::Lower>();
  T = Eigen::MatrixXd::Identity(m, m) - T;
  L.triangularView<Eigen::Lower>().transpose().solveInPlace(T);
  C = T.transpose();
  L.triangularView<Eigen::Lower>().transpose().solveInPlace(C);
  T = 0.5 * (C + C.transpose());
  C.swap(T);
}

void InducingPosterior::size_workspace(Eigen::Index dimension) {
  const Eigen::Index m = Z.rows();
  k.resize(m);
  v.resize(m);
  u.resize(m);
  g.resize(m);
  step.resize(w.cols());
  dk_dx.resize(m, dimension);
}

void InducingPosterior::append_column(Eigen::Ref<Eigen::VectorXd> a,
                                      const Eigen::Ref<const Eigen::VectorXd>& y_s) {
  // Allocation-free, on the lower triangles only (as SparseVfe::append): one dsymv, one
  // triangular solve and one fused sweep of the three rank-one updates.
  const Eigen::Index m = Z.rows();
  // (B + a aᵀ)⁻¹ = B⁻¹ − u uᵀ / s, u = B⁻¹ a, s = 1 + aᵀ u ≥ 1. With w' = w + a y_sᵀ and
  // B'⁻¹a = u/s: B'⁻¹w' = B⁻¹w + (u/s)(y_sᵀ − uᵀw), so β changes by g (y_sᵀ − uᵀw)/s, g = L⁻ᵀu.
  symmetric_matrix_vector(B_inverse.data(), static_cast<int>(m), static_cast<int>(m), a.data(),
                          u.data());
  const double s = 1.0 + a.dot(u), inv_s = 1.0 / s;
  step.noalias() = u.transpose() * w;
  step = (y_s.transpose() - step) * inv_s;
  w.noalias() += a * y_s.transpose();
  log_det_B += std::log(s);
  g = u;
  L.triangularView<Eigen::Lower>().transpose().solveInPlace(g);
  // A Aᵀ += a aᵀ, B⁻¹ −= u uᵀ/s, C = L⁻ᵀ (I − B⁻¹) L⁻¹ += g gᵀ/s.
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index below = m - j;
    AAt.col(j).tail(below) += a(j) * a.tail(below);
    B_inverse.col(j).tail(below) -= (inv_s * u(j)) * u.tail(below);
    C.col(j).tail(below) += (inv_s * g(j)) * g.tail(below);
  }
  beta.noalias() += g * step;
}

void InducingPosterior::predict_point(const kernels::Kernel& kernel, double noise,
                                      const Eigen::Ref<const Eigen::VectorXd>& x,
                                      PointPrediction& out) const {
  ILOSA_DEMAND(x.size() == Z.cols() && out.mean.size() == beta.cols() &&
               out.variance_gradient.size() == Z.cols());
  const Eigen::Index m = Z.rows();
  Eigen::Ref<Eigen::MatrixXd> dk_ref(dk_dx);
  kernel.cross_point(x, Z, k, &dk_ref);
  out.mean.noalias() = beta.transpose() * k;
  symmetric_matrix_vector(C.data(), static_cast<int>(m), static_cast<int>(m), k.data(), v.data());
  out.latent_variance = std::max(0.0, kernel.prior_variance() - k.dot(v));
  out.noisy_variance = out.latent_variance + noise;
  out.variance_gradient.noalias() = -2.0 * dk_dx.transpose() * v;
}

void InducingPosterior::predict(const kernels::Kernel& kernel, double noise,
                                const Eigen::Ref<const Eigen::MatrixXd>& X_star,
                                BatchPrediction& out, bool with_variance_gradient) const {
  require(X_star.cols() == Z.cols(), "predict: test inputs have ", X_star.cols(),
          " columns, the GP was fitted on ", Z.cols());
  const Eigen::Index count = X_star.rows();
  Eigen::MatrixXd K_star;
  kernel.cross(X_star, Z, K_star);  // count × M
  out.mean.noalias() = K_star * beta;
  Eigen::MatrixXd V;
  V.noalias() = K_star * C.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd explained = (K_star.array() * V.array()).rowwise().sum();
  out.latent_variance = (kernel.prior_variance() - explained.array()).max(0.0).matrix();
  out.noisy_variance = out.latent_variance.array() + noise;
  if (!with_variance_gradient) {
    out.variance_gradient.resize(0, 0);
    return;
  }
  out.variance_gradient.resize(count, Z.cols());
  Eigen::VectorXd kx(Z.rows());
  Eigen::MatrixXd dk(Z.rows(), Z.cols());
  Eigen::Ref<Eigen::MatrixXd> dk_ref(dk);
  for (Eigen::Index i = 0; i < count; ++i) {
    kernel.cross_point(X_star.row(i).transpose(), Z, kx, &dk_ref);
    out.variance_gradient.row(i).noalias() = -2.0 * (dk.transpose() * V.row(i).transpose());
  }
}

void InducingPosterior::whitened_weights(const kernels::Kernel& kernel,
                                         const Eigen::Ref<const Eigen::VectorXd>& x,
                                         Eigen::Ref<Eigen::VectorXd> out) const {
  kernel.cross_point(x, Z, k, nullptr);
  L.triangularView<Eigen::Lower>().solveInPlace(k);
  out.noalias() = B_inverse.selfadjointView<Eigen::Lower>() * k;
}

}  // namespace ilosa::gp
