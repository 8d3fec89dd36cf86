#pragma once
// The exact log marginal likelihood and its gradient, the training objective:
//   log p(Y | X, θ) = −½ Σ_p y_pᵀ α_p − (P/2) log det K − (N P/2) log 2π,   α = K⁻¹ Y
//   ∂/∂ log θ_i     = ½ tr((α αᵀ − P K⁻¹) ∂K/∂ log θ_i)
// with K = K_θ(X, X) + jitter I. All P outputs share the kernel.
#include <Eigen/Core>

#include "gp/dense_cholesky.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::gp {

/// log p(Y | X, θ) for the kernel's current θ, and its gradient if `gradient` is not null.
/// Throws NumericalError when K cannot be factorised even with the jitter ladder.
double exact_log_marginal_likelihood(const kernels::Kernel& kernel,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const JitterOptions& jitter, Eigen::VectorXd* gradient,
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
