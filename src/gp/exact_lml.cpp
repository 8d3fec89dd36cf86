#include "gp/exact_lml.hpp"

#include <cmath>
#include <vector>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace ilosa::gp {
namespace {

using ArrayMap = Eigen::Map<Eigen::ArrayXd>;

double lml_value(const Eigen::Ref<const Eigen::MatrixXd>& Y, const Eigen::MatrixXd& alpha,
                 const Eigen::MatrixXd& L) {
  const double n = static_cast<double>(Y.rows()), p = static_cast<double>(Y.cols());
  return -0.5 * (Y.array() * alpha.array()).sum() - 0.5 * p * log_determinant_from_cholesky(L) -
         0.5 * n * p * std::log(2.0 * kPi);
}

// The lower triangle of K = c f(r²) + σ² I (the strict upper triangle is left as it is) and, if
// `slope` is not null, f'(r²) in its lower triangle: column by column, one profile call per
// column segment (vectorised), the scaled inputs Z = X / ℓ formed once.
void fused_gram(const kernels::ScaledDistanceForm& form, const Eigen::Ref<const Eigen::MatrixXd>& X,
                ExactLmlWorkspace& w, bool with_slope) {
  const Eigen::Index n = X.rows(), dims = X.cols();
  if (w.K.rows() != n || w.K.cols() != n) w.K.setZero(n, n);  // upper triangle: defined, unused
  if (with_slope && (w.profile_slope.rows() != n || w.profile_slope.cols() != n))
    w.profile_slope.setZero(n, n);
  w.scaled_inputs.resize(n, dims);
  for (Eigen::Index d = 0; d < dims; ++d)
    w.scaled_inputs.col(d) = X.col(d) * (1.0 / form.profile->length_scale_of(d));
  const Eigen::MatrixXd& Z = w.scaled_inputs;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index m = n - j;
    ArrayMap k(w.K.col(j).data() + j, m);
    // Differences, not |a|² + |b|² − 2ab: no cancellation for nearby points (as the kernels).
    k = (Z.col(0).segment(j, m).array() - Z(j, 0)).square();
    for (Eigen::Index d = 1; d < dims; ++d)
      k += (Z.col(d).segment(j, m).array() - Z(j, d)).square();
    if (with_slope) {
      ArrayMap slope(w.profile_slope.col(j).data() + j, m);
      Eigen::Ref<Eigen::ArrayXd> slope_ref(slope);
      form.profile->evaluate_profile(k, k, &slope_ref);
    } else {
      form.profile->evaluate_profile(k, k, nullptr);
    }
    if (form.scale_index >= 0) k *= form.scale;
    k(0) += form.noise;
  }
}

// ½ Σ_ij W_ij ∂K_ij/∂ log θ with W = ααᵀ − P K⁻¹, over the lower triangle of K⁻¹ (in w.L) with
// the off-diagonal entries counted twice:
//   ∂K/∂ log c   = c f = K − σ² I,    ∂K/∂ log σ² = σ² I,
//   ∂K/∂ log ℓ_d = c f'(r²) · (−2 (z_id − z_jd)²)   (z = x / ℓ).
void fused_gradient(const kernels::ScaledDistanceForm& form, int parameters, ExactLmlWorkspace& w,
                    Eigen::VectorXd& gradient) {
  const Eigen::Index n = w.K.rows(), dims = w.scaled_inputs.cols(), outputs = w.alpha.cols();
  const Eigen::MatrixXd& Z = w.scaled_inputs;
  const double p = static_cast<double>(outputs);
  double scale_term = 0, trace_w = 0;
  Eigen::VectorXd length_terms = Eigen::VectorXd::Zero(dims);
  w.column.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index m = n - j;
    auto wj = w.column.head(m);
    wj = -p * w.L.col(j).segment(j, m).array();
    for (Eigen::Index q = 0; q < outputs; ++q)
      wj += w.alpha.col(q).segment(j, m).array() * w.alpha(j, q);
    trace_w += wj(0);
    wj(0) *= 0.5;  // the diagonal once, the off-diagonal pairs (i, j) and (j, i) as one
    scale_term += (wj * w.K.col(j).segment(j, m).array()).sum() - wj(0) * form.noise;
    wj *= w.profile_slope.col(j).segment(j, m).array();
    for (Eigen::Index d = 0; d < dims; ++d)
      length_terms(d) += (wj * (Z.col(d).segment(j, m).array() - Z(j, d)).square()).sum();
  }
  gradient.setZero(parameters);
  const double c = form.scale;
  if (form.profile->ard()) {
    for (Eigen::Index d = 0; d < dims; ++d)
      gradient(form.length_scale_index + d) = -2.0 * c * length_terms(d);
  } else {
    gradient(form.length_scale_index) = -2.0 * c * length_terms.sum();
  }
  if (form.scale_index >= 0) gradient(form.scale_index) = scale_term;
  if (form.noise_index >= 0) gradient(form.noise_index) = 0.5 * form.noise * trace_w;
}

}  // namespace

Eigen::VectorXd lml_gradient_from_inverse(const kernels::Kernel& kernel,
                                          const Eigen::Ref<const Eigen::MatrixXd>& X,
                                          const Eigen::Ref<const Eigen::MatrixXd>& alpha,
                                          const Eigen::Ref<const Eigen::MatrixXd>& K_inverse) {
  Eigen::MatrixXd W = -static_cast<double>(alpha.cols()) * K_inverse;
  W.noalias() += alpha * alpha.transpose();
  Eigen::VectorXd gradient(kernel.num_hyperparameters());
  kernel.contract_gram_gradients(X, W, gradient);
  return 0.5 * gradient;
}

double exact_log_marginal_likelihood_reference(const kernels::Kernel& kernel,
                                               const Eigen::Ref<const Eigen::MatrixXd>& X,
                                               const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                               const JitterOptions& jitter,
                                               Eigen::VectorXd* gradient,
                                               FactorizationReport* report) {
  ILOSA_DEMAND(X.rows() == Y.rows());
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd K, L;
  kernel.gram(X, K);
  const FactorizationReport done = factorize_with_jitter(K, jitter, L);
  if (report) *report = done;
  Eigen::MatrixXd alpha = Y;
  cholesky_solve_in_place(L, alpha);
  const double lml = lml_value(Y, alpha, L);
  if (gradient) {
    inverse_from_cholesky_in_place(L.data(), static_cast<int>(n), static_cast<int>(n));
    L.triangularView<Eigen::StrictlyUpper>() = L.transpose();  // the full symmetric K⁻¹
    *gradient = lml_gradient_from_inverse(kernel, X, alpha, L);
  }
  return lml;
}

double exact_log_marginal_likelihood(const kernels::Kernel& kernel,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const JitterOptions& jitter, Eigen::VectorXd* gradient,
                                     FactorizationReport* report, ExactLmlWorkspace* workspace) {
  ILOSA_DEMAND(X.rows() == Y.rows());
  const auto form = kernels::match_scaled_distance(kernel);
  if (!form || X.cols() == 0)
    return exact_log_marginal_likelihood_reference(kernel, X, Y, jitter, gradient, report);
  ExactLmlWorkspace local;
  ExactLmlWorkspace& w = workspace ? *workspace : local;
  fused_gram(*form, X, w, gradient != nullptr);
  const FactorizationReport done = factorize_with_jitter(w.K, jitter, w.L);
  if (report) *report = done;
  w.alpha = Y;
  cholesky_solve_in_place(w.L, w.alpha);
  const double lml = lml_value(Y, w.alpha, w.L);
  if (gradient) {
    const int n = static_cast<int>(X.rows());
    inverse_from_cholesky_in_place(w.L.data(), n, n);  // lower triangle of K⁻¹
    fused_gradient(*form, kernel.num_hyperparameters(), w, *gradient);
  }
  return lml;
}

void kernel_diagonal_gradients(const kernels::Kernel& kernel,
                               const Eigen::Ref<const Eigen::RowVectorXd>& z,
                               Eigen::VectorXd& d_prior, Eigen::VectorXd& d_noise) {
  Eigen::MatrixXd twice(2, z.size());
  twice.row(0) = z;
  twice.row(1) = z;
  Eigen::Matrix2d diagonal = Eigen::Matrix2d::Zero(), off = Eigen::Matrix2d::Zero();
  diagonal(0, 0) = 1;
  off(0, 1) = off(1, 0) = 0.5;
  const int p = kernel.num_hyperparameters();
  Eigen::VectorXd with_noise(p);
  d_prior.resize(p);
  kernel.contract_gram_gradients(twice, diagonal, with_noise);
  kernel.contract_gram_gradients(twice, off, d_prior);
  d_noise = with_noise - d_prior;
}

}  // namespace ilosa::gp
