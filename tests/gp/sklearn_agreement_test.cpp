// Agreement with an independent implementation: scikit-learn's GaussianProcessRegressor on a
// LASA shape and on a 3-D trajectory (fixtures from make_sklearn_fixtures.py), to 1e-8 relative.
#include <gtest/gtest.h>

#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "kernels/kernel_registry.hpp"
#include "sklearn_fixtures.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp {
namespace {

constexpr double kRelativeTolerance = 1e-8;

TEST(SklearnAgreement, LmlGradientMeansAndVariancesMatchTo1e8Relative) {
  const auto fixtures = ilosa::testing::load_sklearn_fixtures();
  ASSERT_GE(fixtures.at("fixed").size(), 5u);
  for (const auto& c : fixtures.at("fixed")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const Eigen::MatrixXd X = ilosa::testing::to_matrix(c.at("X"));
    const Eigen::MatrixXd Y = ilosa::testing::to_matrix(c.at("Y"));
    const Eigen::MatrixXd X_star = ilosa::testing::to_matrix(c.at("X_star"));
    auto kernel = kernels::make_kernel(c.at("kernel_spec").get<std::string>());
    ExactGpOptions options;
    options.jitter.initial_jitter = c.at("jitter").get<double>();
    options.jitter.max_attempts = 1;  // scikit-learn has no ladder: the same matrix or nothing
    ExactGp gp(options);
    gp.fit(*kernel, X, Y);

    const double lml = c.at("lml").get<double>();
    EXPECT_NEAR(gp.log_marginal_likelihood(), lml, kRelativeTolerance * std::abs(lml));
    const Eigen::VectorXd expected_gradient = ilosa::testing::to_vector(c.at("lml_gradient"));
    EXPECT_TRUE(ilosa::testing::MatricesNear(
        gp.log_marginal_likelihood_gradient(), expected_gradient,
        kRelativeTolerance * expected_gradient.norm(), kRelativeTolerance));
    Eigen::VectorXd standalone_gradient;
    const double standalone =
        exact_log_marginal_likelihood(gp.kernel(), X, Y, options.jitter, &standalone_gradient);
    EXPECT_NEAR(standalone, lml, kRelativeTolerance * std::abs(lml));
    EXPECT_TRUE(ilosa::testing::MatricesNear(standalone_gradient, expected_gradient,
                                             kRelativeTolerance * expected_gradient.norm(),
                                             kRelativeTolerance));

    BatchPrediction batch;
    gp.predict(X_star, batch, false);
    const Eigen::MatrixXd expected_mean = ilosa::testing::to_matrix(c.at("mean"));
    EXPECT_TRUE(ilosa::testing::MatricesNear(
        batch.mean, expected_mean, kRelativeTolerance * expected_mean.cwiseAbs().maxCoeff(),
        kRelativeTolerance));
    const Eigen::VectorXd expected_variance =
        ilosa::testing::to_vector(c.at("variance_with_noise"));
    const Eigen::VectorXd variance = batch.latent_variance.array() + gp.kernel().noise_variance();
    EXPECT_TRUE(ilosa::testing::MatricesNear(variance, expected_variance, 0.0, kRelativeTolerance));

    auto point = gp.make_point_prediction();
    for (Eigen::Index i = 0; i < X_star.rows(); ++i) {
      gp.predict_point(X_star.row(i).transpose(), point);
      EXPECT_TRUE(
          ilosa::testing::MatricesNear(point.mean, batch.mean.row(i).transpose(), 1e-14, 1e-10));
      // Both paths cancel k(x,x) − k*ᵀK⁻¹k* in different orders: agree to 1e-10 of the prior
      // (round-off ≈ ε·cond(K)·prior, cond(K) up to 1e5 in these cases).
      EXPECT_NEAR(point.latent_variance, batch.latent_variance(i),
                  1e-10 * gp.kernel().prior_variance());
    }
  }
}

}  // namespace
}  // namespace ilosa::gp
