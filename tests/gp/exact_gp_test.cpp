// The exact GP: appends and target changes against refits, the jitter ladder, bad input.
#include <random>

#include <Eigen/Cholesky>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "kernels/kernel_registry.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp {
namespace {

using ::testing::HasSubstr;

struct Data {
  Eigen::MatrixXd X, Y;
};

Data helix(int n) {
  Data d{Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 2)};
  for (int i = 0; i < n; ++i) {
    const double s = 0.05 * i;
    d.X.row(i) << 0.5 + 0.2 * std::cos(s), 0.2 * std::sin(s), 0.3 + 0.01 * i;
    d.Y.row(i) << std::sin(3 * s), 0.02 * std::cos(s);
  }
  return d;
}

void expect_same_predictions(const ExactGp& a, const ExactGp& b, double tolerance) {
  const Eigen::MatrixXd X_star = helix(40).X.array() + 0.004;
  BatchPrediction pa, pb;
  a.predict(X_star, pa, true);
  b.predict(X_star, pb, true);
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.mean, pb.mean, tolerance));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.latent_variance, pb.latent_variance, tolerance));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.variance_gradient, pb.variance_gradient, tolerance));
  EXPECT_NEAR(a.log_marginal_likelihood(), b.log_marginal_likelihood(),
              tolerance * std::abs(b.log_marginal_likelihood()));
}

TEST(ExactGp, AppendThenPredictEqualsBatchFit) {
  const Data all = helix(60);
  auto kernel = kernels::make_kernel("ilosa");
  ExactGp incremental;
  incremental.fit(*kernel, all.X.topRows(20), all.Y.topRows(20));
  for (int i = 20; i < 60; ++i)
    incremental.append(all.X.row(i).transpose(), all.Y.row(i).transpose());
  ExactGp batch;
  batch.fit(*kernel, all.X, all.Y);
  EXPECT_EQ(incremental.size(), 60);
  EXPECT_EQ(incremental.refactorizations_on_append(), 0);
  expect_same_predictions(incremental, batch, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(incremental.log_marginal_likelihood_gradient(),
                                           batch.log_marginal_likelihood_gradient(), 1e-6, 1e-9));
}

TEST(ExactGp, AppendingADuplicateWithoutNoiseRefactorisesWithJitter) {
  Data all{Eigen::MatrixXd(10, 3), Eigen::MatrixXd(10, 2)};
  for (int i = 0; i < 10; ++i) {  // well separated: K is well conditioned without noise
    all.X.row(i) << 0.5 * i, 0.3 * (i % 3), 0.0;
    all.Y.row(i) << std::sin(i), std::cos(i);
  }
  auto kernel = kernels::make_kernel("rbf(length_scale=0.3)");
  ExactGp gp;
  gp.fit(*kernel, all.X, all.Y);
  gp.append(all.X.row(3).transpose(), all.Y.row(3).transpose());  // the pivot is ~0
  EXPECT_EQ(gp.refactorizations_on_append(), 1);
  EXPECT_EQ(gp.size(), 11);
  Data with_duplicate = all;
  with_duplicate.X.conservativeResize(11, 3);
  with_duplicate.Y.conservativeResize(11, 2);
  with_duplicate.X.row(10) = all.X.row(3);
  with_duplicate.Y.row(10) = all.Y.row(3);
  ExactGp batch;
  batch.fit(*kernel, with_duplicate.X, with_duplicate.Y);
  expect_same_predictions(gp, batch, 1e-9);
}

TEST(ExactGp, AddToTargetsEqualsRefit) {
  const Data all = helix(50);
  auto kernel = kernels::make_kernel("ilosa");
  ExactGp changed;
  changed.fit(*kernel, all.X, all.Y);
  const Eigen::MatrixXd dY = 0.01 * Eigen::MatrixXd::Random(50, 2);
  changed.add_to_targets(dY);
  ExactGp refit;
  refit.fit(*kernel, all.X, all.Y + dY);
  expect_same_predictions(changed, refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(changed.targets(), all.Y + dY, 1e-15));
}

TEST(ExactGp, RankOneAndRowTargetChangesEqualRefit) {
  const Data all = helix(50);
  auto kernel = kernels::make_kernel("ilosa");
  ExactGp changed;
  changed.fit(*kernel, all.X, all.Y);
  const Eigen::VectorXd w = Eigen::VectorXd::Random(50);
  const Eigen::Vector2d e(0.02, -0.01), dy(0.3, 0.1);
  changed.add_rank_one_to_targets(w, e);
  changed.add_to_target_row(0, dy);
  changed.add_to_target_row(17, dy);
  changed.add_to_target_row(49, -dy);
  Eigen::MatrixXd Y = all.Y + w * e.transpose();
  Y.row(0) += dy.transpose();
  Y.row(17) += dy.transpose();
  Y.row(49) -= dy.transpose();
  ExactGp refit;
  refit.fit(*kernel, all.X, Y);
  expect_same_predictions(changed, refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(changed.targets(), Y, 1e-15));
  EXPECT_THROW(changed.add_to_target_row(50, dy), InvalidInput);
  EXPECT_THROW(changed.add_rank_one_to_targets(w.head(3), e), InvalidInput);
}

TEST(ExactGp, SolvedRankOneChangeWithTheStepsWeightsEqualsRefit) {
  // The kernel-scaled rule's direction is k*/Σ_max, whose K⁻¹w the step already computed.
  const Data all = helix(50);
  auto kernel = kernels::make_kernel("ilosa");
  ExactGp changed;
  changed.fit(*kernel, all.X, all.Y);
  auto p = changed.make_point_prediction();
  changed.predict_point(all.X.row(20).transpose() + Eigen::Vector3d(0.005, 0, 0), p);
  const double scale = 1.0 / 0.3;
  const Eigen::VectorXd w = scale * changed.last_cross_covariance();
  const Eigen::VectorXd K_inverse_w = scale * changed.last_point_weights();
  const Eigen::Vector2d e(0.02, -0.01);
  changed.add_solved_rank_one_to_targets(w, K_inverse_w, e);
  const Eigen::MatrixXd Y = all.Y + w * e.transpose();
  ExactGp refit;
  refit.fit(*kernel, all.X, Y);
  expect_same_predictions(changed, refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(changed.targets(), Y, 1e-15));
  EXPECT_THROW(changed.add_solved_rank_one_to_targets(w, K_inverse_w.head(3), e), InvalidInput);
}

TEST(ExactGp, LastWeightsAreTheInverseTimesTheCrossCovariance) {
  const Data all = helix(30);
  ExactGp gp;
  gp.fit(*kernels::make_kernel("ilosa"), all.X, all.Y);
  auto p = gp.make_point_prediction();
  const Eigen::Vector3d x = all.X.row(5).transpose() + Eigen::Vector3d(0.01, 0, 0);
  gp.predict_point(x, p);
  Eigen::MatrixXd K, k;
  gp.kernel().gram(all.X, K);
  K.diagonal().array() += gp.factorization_report().jitter;
  gp.kernel().cross(all.X, x.transpose(), k);
  EXPECT_TRUE(ilosa::testing::MatricesNear(gp.last_cross_covariance(), k, 1e-15));
  EXPECT_TRUE(ilosa::testing::MatricesNear(gp.last_point_weights(), K.ldlt().solve(k), 1e-6, 1e-7));
}

TEST(ExactGp, JitterLadderIsReportedAndBounded) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(3, 1);  // three samples at one place, no noise
  const Eigen::MatrixXd Y = Eigen::MatrixXd::Ones(3, 1);
  auto kernel = kernels::make_kernel("rbf");
  ExactGpOptions no_ladder;
  no_ladder.jitter.initial_jitter = 0;
  no_ladder.jitter.max_attempts = 1;
  ExactGp strict(no_ladder);
  try {
    strict.fit(*kernel, X, Y);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not positive definite"));
  }
  ExactGpOptions ladder;
  ladder.jitter.initial_jitter = 0;
  ExactGp tolerant(ladder);
  tolerant.fit(*kernel, X, Y);
  EXPECT_GT(tolerant.factorization_report().attempts, 1);
  EXPECT_GT(tolerant.factorization_report().jitter, 0.0);
}

std::string fit_error(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                      const std::string& spec = "ilosa") {
  try {
    ExactGp gp;
    gp.fit(*kernels::make_kernel(spec), X, Y);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExactGp, BadInputNamesTheFieldAndTheValue) {
  const Data d = helix(5);
  EXPECT_THAT(fit_error(Eigen::MatrixXd(0, 3), Eigen::MatrixXd(0, 2)),
              HasSubstr("inputs are empty"));
  EXPECT_THAT(fit_error(d.X, d.Y.topRows(4)), HasSubstr("5 input rows but 4 target rows"));
  Eigen::MatrixXd X_nan = d.X;
  X_nan(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(fit_error(X_nan, d.Y), HasSubstr("input (2, 1) is nan"));
  Eigen::MatrixXd Y_inf = d.Y;
  Y_inf(4, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THAT(fit_error(d.X, Y_inf), HasSubstr("target (4, 0) is inf"));
  EXPECT_THAT(fit_error(d.X, d.Y, "rbf(ard,length_scale=[0.1,0.2])"),
              HasSubstr("2 length scales but the inputs have 3"));
  EXPECT_THROW(kernels::make_kernel("rbf(length_scale=-1)"), InvalidInput);
  EXPECT_THROW(kernels::make_kernel("gaussian"), InvalidInput);
  ExactGp gp;
  gp.fit(*kernels::make_kernel("ilosa"), d.X, d.Y);
  EXPECT_THROW(gp.append(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)), InvalidInput);
  EXPECT_THROW(gp.add_to_targets(Eigen::MatrixXd::Zero(4, 2)), InvalidInput);
  BatchPrediction out;
  EXPECT_THROW(gp.predict(Eigen::MatrixXd::Zero(2, 2), out, false), InvalidInput);
}

TEST(ExactGp, VarianceFallsToTheNoiseAtTheDataAndRisesAway) {
  const Data d = helix(30);
  ExactGp gp;
  gp.fit(*kernels::make_kernel("ilosa"), d.X, d.Y);
  auto p = gp.make_point_prediction();
  gp.predict_point(d.X.row(10).transpose(), p);
  const double near = p.noisy_variance;
  gp.predict_point(Eigen::Vector3d(3, 3, 3), p);
  EXPECT_NEAR(p.latent_variance, gp.kernel().prior_variance(), 1e-12);
  EXPECT_NEAR(p.noisy_variance, gp.kernel().prior_variance() + gp.observation_noise(), 1e-12);
  EXPECT_LT(near, 0.5 * p.noisy_variance);
  EXPECT_TRUE(p.mean.isZero(1e-12));  // far away the mean returns to the zero prior
}

TEST(ExactGp, CloneIsIndependent) {
  const Data d = helix(20);
  ExactGp gp;
  gp.fit(*kernels::make_kernel("ilosa"), d.X, d.Y);
  auto copy = gp.clone();
  gp.append(Eigen::Vector3d(0.1, 0.1, 0.1), Eigen::Vector2d(1, 1));
  EXPECT_EQ(copy->size(), 20);
  EXPECT_EQ(gp.size(), 21);
}

}  // namespace
}  // namespace ilosa::gp
