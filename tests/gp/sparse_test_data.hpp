#pragma once
// Shared fixtures of the sparse/compact regressor tests: a seeded noisy 3-D helix (two outputs)
// and a comparison of two regressors' predictions, evidence and gradient.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gp/regressor.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp::testdata {

struct Data {
  Eigen::MatrixXd X, Y;
};

inline Data helix(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);
  Data d{Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 2)};
  for (int i = 0; i < n; ++i) {
    const double s = 6.0 * i / n;
    d.X.row(i) << 0.5 + 0.2 * std::cos(s) + noise(rng), 0.2 * std::sin(s) + noise(rng),
        0.3 + 0.05 * s + noise(rng);
    d.Y.row(i) << std::sin(2 * s) + noise(rng), 0.3 * std::cos(s) + noise(rng);
  }
  return d;
}

/// Same means, variances, variance gradients (at 25 off-data points), evidence and gradient.
inline void expect_same(const Regressor& a, const Regressor& b, double tolerance) {
  const Eigen::MatrixXd X_star = helix(25, 99).X;
  BatchPrediction pa, pb;
  a.predict(X_star, pa, true);
  b.predict(X_star, pb, true);
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.mean, pb.mean, tolerance, tolerance));
  EXPECT_TRUE(
      ilosa::testing::MatricesNear(pa.latent_variance, pb.latent_variance, tolerance, tolerance));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.variance_gradient, pb.variance_gradient, tolerance,
                                           tolerance));
  EXPECT_NEAR(a.log_marginal_likelihood(), b.log_marginal_likelihood(),
              tolerance * (1 + std::abs(b.log_marginal_likelihood())));
  EXPECT_TRUE(ilosa::testing::MatricesNear(a.log_marginal_likelihood_gradient(),
                                           b.log_marginal_likelihood_gradient(), tolerance,
                                           tolerance));
  EXPECT_EQ(a.size(), b.size());
}

}  // namespace ilosa::gp::testdata
