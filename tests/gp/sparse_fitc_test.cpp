// FITC (sparse-fitc): equality with the exact GP when Z = X, convergence as M grows, central
// differences of the evidence's θ-gradient, appends and target corrections against refits.
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "gp/sparse_fitc.hpp"
#include "gp/sparse_inducing.hpp"
#include "kernels/kernel_registry.hpp"
#include "sparse_test_data.hpp"
#include "test_support/finite_difference.hpp"

namespace ilosa::gp {
namespace {

using testdata::Data;
using testdata::expect_same;
using testdata::helix;

const char* kKernel = "const(value=0.5)*rbf(ard,length_scale=0.15)+white(noise=0.01)";

SparseFitcOptions with_inducing(const Eigen::MatrixXd& Z, Eigen::Index chunk = 1024) {
  SparseFitcOptions options;
  options.inducing_inputs = Z;
  options.chunk_rows = chunk;
  return options;
}

TEST(SparseFitc, EqualsTheExactGpWhenTheInducingInputsAreTheData) {
  const Data d = helix(40, 1);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  SparseFitc fitc(with_inducing(d.X, 15));
  fitc.fit(*kernel, d.X, d.Y);
  expect_same(fitc, exact, 1e-6);
  // Q = K on the data, so Λ is the white noise alone.
  EXPECT_TRUE(ilosa::testing::MatricesNear(fitc.per_sample_variance(),
                                           Eigen::VectorXd::Constant(40, 0.01), 1e-8));
}

TEST(SparseFitc, ApproachesTheExactGpAsTheInducingSetGrows) {
  const Data d = helix(120, 3);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  const Eigen::MatrixXd X_star = helix(50, 4).X;
  BatchPrediction pe;
  exact.predict(X_star, pe, false);
  double previous_error = std::numeric_limits<double>::infinity();
  for (const Eigen::Index m : {4, 8, 16, 32, 64}) {
    SCOPED_TRACE("M = " + std::to_string(m));
    SparseFitcOptions options;
    options.inducing = m;
    options.selection = "greedy-variance";
    SparseFitc fitc(options);
    fitc.fit(*kernel, d.X, d.Y);
    BatchPrediction pf;
    fitc.predict(X_star, pf, false);
    const double error = (pf.mean - pe.mean).cwiseAbs().maxCoeff();
    EXPECT_LT(error, previous_error * 1.01);
    previous_error = error;
    if (m == 64) {
      EXPECT_NEAR(fitc.log_marginal_likelihood(), exact.log_marginal_likelihood(),
                  1e-3 * std::abs(exact.log_marginal_likelihood()));
    }
  }
  EXPECT_LT(previous_error, 1e-3);
}

// Central differences, h = 1e-5, tolerance 1e-5 relative + 1e-5 absolute (as for sparse-vfe).
class FitcGradient : public ::testing::TestWithParam<std::string> {};

TEST_P(FitcGradient, MatchesCentralDifferencesAtRandomTheta) {
  SCOPED_TRACE("seed 7, kernel " + GetParam());
  std::mt19937_64 rng(7);
  const Data d = helix(50, 5);
  auto kernel = kernels::make_kernel(GetParam());
  kernel->bind_input_dimension(3);
  // Z off the data (Λ then varies along the data) and several chunks, the last one short.
  Eigen::MatrixXd Z = gather_rows(d.X, select_inducing_indices("subsample", *kernel, d.X, 12));
  Z.array() += 0.01;
  const SparseFitcOptions options = with_inducing(Z, 17);
  const Eigen::VectorXd lo = kernel->log_lower_bounds(), hi = kernel->log_upper_bounds();
  const double h = 1e-5;
  auto evidence = [&](const Eigen::VectorXd& theta) {
    kernel->set_log_hyperparameters(theta);
    SparseFitc fitc(options);
    fitc.fit(*kernel, d.X, d.Y);
    return fitc.log_marginal_likelihood();
  };
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd theta(lo.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    kernel->set_log_hyperparameters(theta);
    SparseFitc fitc(options);
    fitc.fit(*kernel, d.X, d.Y);
    const Eigen::VectorXd analytic = fitc.log_marginal_likelihood_gradient();
    const Eigen::VectorXd numeric = ilosa::testing::central_difference_gradient(evidence, theta, h);
    EXPECT_TRUE(ilosa::testing::MatricesNear(analytic, numeric, 1e-5, 1e-5))
        << "theta " << theta.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, FitcGradient,
    ::testing::Values(
        "ilosa",
        "const(bounds=[0.01,1])*matern52(ard,bounds=[0.05,1])+white(noise=0.01,bounds=[1e-3,0.1])",
        "wendland(ard,length_scale=1,bounds=[0.3,2])+white(noise=0.01,bounds=[1e-3,0.1])"));

TEST(SparseFitc, AppendsEqualARefit) {
  const Data d = helix(90, 10);
  const auto kernel = kernels::make_kernel(kKernel);
  SparseFitcOptions options;
  options.inducing = 15;
  SparseFitc grown(options);
  grown.fit(*kernel, d.X.topRows(60), d.Y.topRows(60));
  for (int i = 60; i < 90; ++i) grown.append(d.X.row(i).transpose(), d.Y.row(i).transpose());
  SparseFitc refit(with_inducing(grown.inducing_inputs()));
  refit.fit(*kernel, d.X, d.Y);
  expect_same(grown, refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(grown.targets(), d.Y, 0));
}

TEST(SparseFitc, TargetCorrectionsEqualARefit) {
  const Data d = helix(70, 11);
  const auto kernel = kernels::make_kernel(kKernel);
  SparseFitcOptions options;
  options.inducing = 10;
  options.chunk_rows = 32;
  SparseFitc corrected(options);
  corrected.fit(*kernel, d.X, d.Y);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::MatrixXd dY(70, 2);
  for (Eigen::Index i = 0; i < dY.size(); ++i) dY(i) = noise(rng);
  corrected.add_to_targets(dY);
  SparseFitc refit(with_inducing(corrected.inducing_inputs()));
  refit.fit(*kernel, d.X, d.Y + dY);
  expect_same(corrected, refit, 1e-9);
  EXPECT_THROW(corrected.add_to_targets(dY.topRows(3)), InvalidInput);
}

}  // namespace
}  // namespace ilosa::gp
