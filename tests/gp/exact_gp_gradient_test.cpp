// Finite-difference tests of the exact GP's gradients: the log marginal likelihood w.r.t. log θ
// (with non-zero noise, at random θ across the bounds) and the predictive variance w.r.t. x.
#include <random>

#include <gtest/gtest.h>

#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "kernels/kernel_registry.hpp"
#include "test_support/finite_difference.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp {
namespace {

// Central differences with step h = 1e-5: truncation O(h²) and round-off |LML|·1e-16/h stay
// below 1e-7 of the gradient's scale; the tolerance is 1e-5 relative (+ 1e-5 absolute).
constexpr double kStep = 1e-5;
constexpr double kTolerance = 1e-5;

Eigen::MatrixXd smooth_trajectory(int n, int d, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  Eigen::MatrixXd X(n, d);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n;
    for (int j = 0; j < d; ++j) X(i, j) = 0.3 * std::sin(2.0 * s * (j + 1) + j) + noise(rng);
  }
  return X;
}

class LmlGradient : public ::testing::TestWithParam<std::string> {};

TEST_P(LmlGradient, MatchesCentralDifferencesAtRandomTheta) {
  const std::uint64_t seed = 7;
  SCOPED_TRACE("seed 7, kernel " + GetParam());
  std::mt19937_64 rng(seed);
  const Eigen::MatrixXd X = smooth_trajectory(40, 3, rng);
  const Eigen::MatrixXd Y = (X * Eigen::Vector3d(0.5, -0.2, 0.1)).replicate(1, 2).array().sin();
  auto kernel = kernels::make_kernel(GetParam());
  kernel->bind_input_dimension(3);
  const Eigen::VectorXd lo = kernel->log_lower_bounds(), hi = kernel->log_upper_bounds();
  const JitterOptions jitter;
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd theta(lo.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    kernel->set_log_hyperparameters(theta);
    Eigen::VectorXd analytic;
    exact_log_marginal_likelihood(*kernel, X, Y, jitter, &analytic);
    const Eigen::VectorXd numeric = ilosa::testing::central_difference_gradient(
        [&](const Eigen::VectorXd& t) {
          kernel->set_log_hyperparameters(t);
          return exact_log_marginal_likelihood(*kernel, X, Y, jitter, nullptr);
        },
        theta, kStep);
    kernel->set_log_hyperparameters(theta);
    EXPECT_TRUE(ilosa::testing::MatricesNear(analytic, numeric, kTolerance, kTolerance))
        << "theta " << theta.transpose();
    // The fitted GP gives the same gradient from its stored inverse.
    ExactGp gp;
    gp.fit(*kernel, X, Y);
    EXPECT_TRUE(
        ilosa::testing::MatricesNear(gp.log_marginal_likelihood_gradient(), analytic, 1e-8, 1e-8));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, LmlGradient,
    ::testing::Values(
        "ilosa",
        "const(bounds=[0.01,1])*matern32(ard,bounds=[0.05,1])+white(noise=0.01,bounds=[1e-3,0.1])",
        "const(bounds=[0.01,1])*matern52(ard,bounds=[0.05,1])+white(noise=0.01,bounds=[1e-3,0.1])",
        "const(bounds=[0.01,1])*rq(bounds=[0.05,1],alpha_bounds=[0.2,5])+white(noise=0.01,bounds=["
        "1e-3,0.1])",
        "wendland(ard,length_scale=1,bounds=[0.3,2])+white(noise=0.01,bounds=[1e-3,0.1])"));

class VarianceGradient : public ::testing::TestWithParam<std::string> {};

TEST_P(VarianceGradient, MatchesCentralDifferencesOfTheVariance) {
  std::mt19937_64 rng(11);
  SCOPED_TRACE("seed 11, kernel " + GetParam());
  const Eigen::MatrixXd X = smooth_trajectory(30, 3, rng);
  const Eigen::MatrixXd Y = X.col(0).array().cos().matrix();
  ExactGp gp;
  gp.fit(*kernels::make_kernel(GetParam()), X, Y);
  auto p = gp.make_point_prediction();
  auto p_plus = gp.make_point_prediction();
  auto p_minus = gp.make_point_prediction();
  const double h = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    // Points near the data, where the variance changes fastest.
    const Eigen::Vector3d x = X.row(trial * 3).transpose() + 0.05 * Eigen::Vector3d::Random();
    gp.predict_point(x, p);
    Eigen::Vector3d numeric;
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d xp = x, xm = x;
      xp(d) += h;
      xm(d) -= h;
      gp.predict_point(xp, p_plus);
      gp.predict_point(xm, p_minus);
      numeric(d) = (p_plus.latent_variance - p_minus.latent_variance) / (2 * h);
    }
    // Tolerance: 1e-6 of the prior variance per unit length (round-off ~ prior·1e-16/h = 1e-10).
    EXPECT_TRUE(ilosa::testing::MatricesNear(p.variance_gradient, numeric,
                                             1e-6 * gp.kernel().prior_variance(), 1e-5))
        << "x " << x.transpose();
    BatchPrediction batch;
    gp.predict(x.transpose(), batch, true);
    EXPECT_TRUE(ilosa::testing::MatricesNear(batch.variance_gradient.row(0).transpose(),
                                             p.variance_gradient, 1e-12, 1e-9));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, VarianceGradient,
    ::testing::Values("ilosa", "const(value=0.5)*matern52(ard,length_scale=0.2)+white(noise=0.001)",
                      "const(value=0.5)*matern32(length_scale=0.2)+white(noise=0.001)",
                      "rq(length_scale=0.2,alpha=0.7)+white(noise=0.001)"));

}  // namespace
}  // namespace ilosa::gp
