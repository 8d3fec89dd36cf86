#pragma once
// The exact log marginal likelihood and its gradient, the training objective:
//   log p(Y | X, θ) = −½ Σ_p y_pᵀ α_p − (P/2) log det K − (N P/2) log 2π,   α = K⁻¹ Y
//   ∂/∂ log θ_i     = ½ tr((α αᵀ − P K⁻¹) ∂K/∂ log θ_i)
// with K = K_θ(X, X) + jitter I. All P outputs share the kernel.
//
// Kernels of the form c · f(r²) + σ² δ (kernels/scaled_distance_form.hpp: const*matern32(ard)+
// white, const*rbf(ard)+white, …) take a fused path: one pass over the lower triangle builds K
// and keeps f'(r²), and one pass over the lower triangle of K⁻¹ contracts every gradient term,
// without walking the kernel tree per matrix or forming W = ααᵀ − P K⁻¹ (docs/lasa.md, speed).
// Other kernels go through the kernel interface (exact_log_marginal_likelihood_reference). Both
// give the same K; the gradients differ by round-off only (tests/gp/exact_lml_fused_test.cpp).
#include <Eigen/Core>

#include "gp/dense_cholesky.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::gp {

/// Buffers of one evaluation, reused by the next (one workspace per thread): K, its factor and
/// inverse, f'(r²), α, the scaled inputs.
struct ExactLmlWorkspace {
  Eigen::MatrixXd K, L, profile_slope, alpha, scaled_inputs;
  Eigen::ArrayXd column;
};

/// log p(Y | X, θ) for the kernel's current θ, and its gradient if `gradient` is not null.
/// Throws NumericalError when K cannot be factorised even with the jitter ladder. `workspace`
/// (optional) keeps the buffers between calls.
double exact_log_marginal_likelihood(const kernels::Kernel& kernel,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const JitterOptions& jitter, Eigen::VectorXd* gradient,
                                     FactorizationReport* report = nullptr,
                                     ExactLmlWorkspace* workspace = nullptr);

/// The same through the kernel interface only (gram, then contract_gram_gradients against the
/// full W), for any kernel: the path of kernels without the fused form, and the tests' reference.
double exact_log_marginal_likelihood_reference(const kernels::Kernel& kernel,
                                               const Eigen::Ref<const Eigen::MatrixXd>& X,
                                               const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                               const JitterOptions& jitter,
                                               Eigen::VectorXd* gradient,
                                               FactorizationReport* report = nullptr);

/// The gradient term from α = K⁻¹Y and the full symmetric K⁻¹.
Eigen::VectorXd lml_gradient_from_inverse(const kernels::Kernel& kernel,
                                          const Eigen::Ref<const Eigen::MatrixXd>& X,
                                          const Eigen::Ref<const Eigen::MatrixXd>& alpha,
                                          const Eigen::Ref<const Eigen::MatrixXd>& K_inverse);

/// ∂k(x,x)/∂ log θ (the latent prior variance, into d_prior) and ∂σ²/∂ log θ (the white noise,
/// into d_noise), exactly, from the gram of two samples at the input z: its diagonal carries
/// k(x,x) + σ², its off-diagonal k(x,x) alone (white noise is by sample index). Stationary
/// kernels: the same at every z.
void kernel_diagonal_gradients(const kernels::Kernel& kernel,
                               const Eigen::Ref<const Eigen::RowVectorXd>& z,
                               Eigen::VectorXd& d_prior, Eigen::VectorXd& d_noise);

}  // namespace ilosa::gp
