#include "gp/exact_lml.hpp"

#include <cmath>
#include <vector>

#include "common/errors.hpp"

namespace ilosa::gp {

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

double exact_log_marginal_likelihood(const kernels::Kernel& kernel,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const JitterOptions& jitter, Eigen::VectorXd* gradient,
                                     FactorizationReport* report) {
  ILOSA_DEMAND(X.rows() == Y.rows());
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd K, L;
  kernel.gram(X, K);
  const FactorizationReport done = factorize_with_jitter(K, jitter, L);
  if (report) *report = done;
  Eigen::MatrixXd alpha = Y;
  cholesky_solve_in_place(L, alpha);
  const double p = static_cast<double>(Y.cols());
  const double lml = -0.5 * (Y.array() * alpha.array()).sum() -
                     0.5 * p * log_determinant_from_cholesky(L) -
                     0.5 * static_cast<double>(n) * p * std::log(2.0 * M_PI);
  if (gradient) {
    inverse_from_cholesky_in_place(L.data(), static_cast<int>(n), static_cast<int>(n));
    L.triangularView<Eigen::StrictlyUpper>() = L.transpose();  // the full symmetric K⁻¹
    *gradient = lml_gradient_from_inverse(kernel, X, alpha, L);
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
