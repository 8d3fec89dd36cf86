// The variational sparse GP (sparse-vfe): equality with the exact GP when Z = X, convergence
// towards it as M grows, finite-difference checks of the bound's θ-gradient and of the variance
// gradient, appends and target corrections against refits, inducing selection, the registry.
#include <random>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "gp/sparse_vfe.hpp"
#include "gp/training.hpp"
#include "kernels/kernel_registry.hpp"
#include "test_support/finite_difference.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp {
namespace {

using ::testing::HasSubstr;

struct Data {
  Eigen::MatrixXd X, Y;
};

// A noisy 3-D demonstration (a helix) with two outputs; seeded.
Data demonstration(int n, std::uint64_t seed) {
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

const char* kKernel = "const(value=0.5)*rbf(ard,length_scale=0.15)+white(noise=0.01)";

SparseVfeOptions with_inducing(const Eigen::MatrixXd& Z) {
  SparseVfeOptions options;
  options.inducing_inputs = Z;
  return options;
}

TEST(SparseVfe, EqualsTheExactGpWhenTheInducingInputsAreTheData) {
  const Data d = demonstration(40, 1);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  SparseVfe vfe(with_inducing(d.X));
  vfe.fit(*kernel, d.X, d.Y);
  EXPECT_NEAR(vfe.log_marginal_likelihood(), exact.log_marginal_likelihood(), 1e-6);
  EXPECT_TRUE(ilosa::testing::MatricesNear(vfe.log_marginal_likelihood_gradient(),
                                           exact.log_marginal_likelihood_gradient(), 1e-6));
  const Eigen::MatrixXd X_star = demonstration(25, 2).X;
  BatchPrediction pv, pe;
  vfe.predict(X_star, pv, true);
  exact.predict(X_star, pe, true);
  EXPECT_TRUE(ilosa::testing::MatricesNear(pv.mean, pe.mean, 1e-6));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pv.latent_variance, pe.latent_variance, 1e-6));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pv.variance_gradient, pe.variance_gradient, 1e-6));
  // The noisy variances differ by the exact GP's jitter only.
  EXPECT_TRUE(ilosa::testing::MatricesNear(pv.noisy_variance, pe.noisy_variance, 1e-6));
}

TEST(SparseVfe, ApproachesTheExactGpAsTheInducingSetGrows) {
  const Data d = demonstration(120, 3);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  const Eigen::MatrixXd X_star = demonstration(50, 4).X;
  BatchPrediction pe;
  exact.predict(X_star, pe, false);
  double previous_gap = std::numeric_limits<double>::infinity();
  double previous_error = std::numeric_limits<double>::infinity();
  for (const Eigen::Index m : {4, 8, 16, 32, 64}) {
    SCOPED_TRACE("M = " + std::to_string(m));
    SparseVfeOptions options;
    options.inducing = m;
    options.selection = "greedy-variance";
    SparseVfe vfe(options);
    vfe.fit(*kernel, d.X, d.Y);
    // A lower bound on the exact evidence, tightening as M grows (nested greedy sets).
    const double gap = exact.log_marginal_likelihood() - vfe.log_marginal_likelihood();
    EXPECT_GE(gap, -1e-8);
    EXPECT_LT(gap, previous_gap);
    BatchPrediction pv;
    vfe.predict(X_star, pv, false);
    const double error = (pv.mean - pe.mean).cwiseAbs().maxCoeff();
    EXPECT_LT(error, previous_error * 1.01);
    previous_gap = gap;
    previous_error = error;
  }
  EXPECT_LT(previous_gap, 1e-3 * std::abs(exact.log_marginal_likelihood()));
  EXPECT_LT(previous_error, 1e-3);
}

// Central differences, h = 1e-5: truncation O(h²) and round-off |F|·1e-16/h stay far below the
// 1e-5 relative (+1e-5 absolute) tolerance.
class VfeBoundGradient : public ::testing::TestWithParam<std::string> {};

TEST_P(VfeBoundGradient, MatchesCentralDifferencesAtRandomTheta) {
  SCOPED_TRACE("seed 7, kernel " + GetParam());
  std::mt19937_64 rng(7);
  const Data d = demonstration(50, 5);
  auto kernel = kernels::make_kernel(GetParam());
  kernel->bind_input_dimension(3);
  SparseVfeOptions options;
  options.inducing = 12;
  options.chunk_rows = 17;  // several chunks, the last one short
  const Eigen::MatrixXd Z =
      gather_rows(d.X, select_inducing_indices("subsample", *kernel, d.X, 12));
  options.inducing_inputs = Z;
  const Eigen::VectorXd lo = kernel->log_lower_bounds(), hi = kernel->log_upper_bounds();
  const double h = 1e-5;
  auto bound = [&](const Eigen::VectorXd& theta) {
    kernel->set_log_hyperparameters(theta);
    SparseVfe vfe(options);
    vfe.fit(*kernel, d.X, d.Y);
    return vfe.log_marginal_likelihood();
  };
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd theta(lo.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    kernel->set_log_hyperparameters(theta);
    SparseVfe vfe(options);
    vfe.fit(*kernel, d.X, d.Y);
    const Eigen::VectorXd analytic = vfe.log_marginal_likelihood_gradient();
    const Eigen::VectorXd numeric = ilosa::testing::central_difference_gradient(bound, theta, h);
    EXPECT_TRUE(ilosa::testing::MatricesNear(analytic, numeric, 1e-5, 1e-5))
        << "theta " << theta.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, VfeBoundGradient,
    ::testing::Values(
        "ilosa",
        "const(bounds=[0.01,1])*matern52(ard,bounds=[0.05,1])+white(noise=0.01,bounds=[1e-3,0.1])",
        "wendland(ard,length_scale=1,bounds=[0.3,2])+white(noise=0.01,bounds=[1e-3,0.1])"));

TEST(SparseVfe, InducingInputGradientMatchesCentralDifferences) {
  const Data d = demonstration(60, 18);
  const auto kernel = kernels::make_kernel(kKernel);
  kernel->bind_input_dimension(3);
  SparseVfeOptions options;
  options.chunk_rows = 25;
  options.inducing_inputs =
      gather_rows(d.X, select_inducing_indices("subsample", *kernel, d.X, 8)).array() + 0.01;
  SparseVfe vfe(options);
  vfe.fit(*kernel, d.X, d.Y);
  const Eigen::MatrixXd analytic = vfe.inducing_inputs_gradient();
  Eigen::MatrixXd numeric(analytic.rows(), analytic.cols());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < numeric.rows(); ++i)
    for (Eigen::Index j = 0; j < numeric.cols(); ++j) {
      SparseVfeOptions plus = options, minus = options;
      plus.inducing_inputs(i, j) += h;
      minus.inducing_inputs(i, j) -= h;
      SparseVfe a(plus), b(minus);
      a.fit(*kernel, d.X, d.Y);
      b.fit(*kernel, d.X, d.Y);
      numeric(i, j) = (a.log_marginal_likelihood() - b.log_marginal_likelihood()) / (2 * h);
    }
  // Round-off of the difference: |F| ~ 1e2, 1e-16·1e2/1e-6 ~ 1e-8, well inside the tolerance.
  EXPECT_TRUE(ilosa::testing::MatricesNear(analytic, numeric, 1e-4, 1e-5));
  EXPECT_GT(analytic.cwiseAbs().maxCoeff(), 1.0);  // a non-trivial gradient
}

TEST(SparseVfe, VarianceGradientMatchesCentralDifferences) {
  const Data d = demonstration(80, 6);
  SparseVfeOptions options;
  options.inducing = 20;
  SparseVfe vfe(options);
  vfe.fit(*kernels::make_kernel(kKernel), d.X, d.Y);
  auto p = vfe.make_point_prediction(), plus = p, minus = p;
  const double h = 1e-6;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::Vector3d x = d.X.row(trial * 10).transpose();
    for (int k = 0; k < 3; ++k) x(k) += offset(rng);
    vfe.predict_point(x, p);
    Eigen::Vector3d numeric;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xp = x, xm = x;
      xp(k) += h;
      xm(k) -= h;
      vfe.predict_point(xp, plus);
      vfe.predict_point(xm, minus);
      numeric(k) = (plus.latent_variance - minus.latent_variance) / (2 * h);
    }
    EXPECT_TRUE(ilosa::testing::MatricesNear(p.variance_gradient, numeric, 1e-6, 1e-5))
        << "x " << x.transpose();
    BatchPrediction batch;
    vfe.predict(x.transpose(), batch, true);
    EXPECT_TRUE(ilosa::testing::MatricesNear(batch.mean.row(0).transpose(), p.mean, 1e-12));
    EXPECT_NEAR(batch.latent_variance(0), p.latent_variance, 1e-12);
    EXPECT_NEAR(batch.noisy_variance(0), p.noisy_variance, 1e-12);
    EXPECT_TRUE(ilosa::testing::MatricesNear(batch.variance_gradient.row(0).transpose(),
                                             p.variance_gradient, 1e-12, 1e-9));
  }
}

void expect_same(const SparseVfe& a, const SparseVfe& b, double tolerance) {
  const Eigen::MatrixXd X_star = demonstration(30, 9).X;
  BatchPrediction pa, pb;
  a.predict(X_star, pa, true);
  b.predict(X_star, pb, true);
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.mean, pb.mean, tolerance));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.latent_variance, pb.latent_variance, tolerance));
  EXPECT_TRUE(ilosa::testing::MatricesNear(pa.variance_gradient, pb.variance_gradient, tolerance));
  EXPECT_NEAR(a.log_marginal_likelihood(), b.log_marginal_likelihood(),
              tolerance * std::abs(b.log_marginal_likelihood()));
  EXPECT_TRUE(ilosa::testing::MatricesNear(a.log_marginal_likelihood_gradient(),
                                           b.log_marginal_likelihood_gradient(), tolerance,
                                           tolerance));
  EXPECT_EQ(a.size(), b.size());
}

// 75 appends: A Aᵀ takes the appended columns 32 at a time, so this covers two flushes and 11
// pending columns.
TEST(SparseVfe, AppendsEqualARefit) {
  const Data d = demonstration(135, 10);
  const auto kernel = kernels::make_kernel(kKernel);
  SparseVfeOptions options;
  options.inducing = 15;
  SparseVfe grown(options);
  grown.fit(*kernel, d.X.topRows(60), d.Y.topRows(60));
  for (int i = 60; i < 135; ++i) grown.append(d.X.row(i).transpose(), d.Y.row(i).transpose());
  SparseVfe refit(with_inducing(grown.inducing_inputs()));
  refit.fit(*kernel, d.X, d.Y);
  expect_same(grown, refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(grown.inputs(), d.X, 0));
  EXPECT_TRUE(ilosa::testing::MatricesNear(grown.targets(), d.Y, 0));
}

// The data passes are split over threads with a fixed summation order (16 slots of chunks), so
// the bound, its gradients and the predictor do not depend on the thread count. Asserted to
// 1e-13 relative (bit-equality is expected with a single-threaded BLAS, but not part of the
// contract), on 37 chunks (more than the 16 slots, the last chunk short).
TEST(SparseVfe, ResultsDoNotDependOnTheThreadCount) {
  const Data d = demonstration(300, 14);
  const auto kernel = kernels::make_kernel(kKernel);
  SparseVfeOptions options;
  options.inducing = 20;
  options.chunk_rows = 8;
  SparseVfe one(options);
  one.fit(*kernel, d.X, d.Y);
  for (int threads : {2, 3}) {
    options.threads = threads;
    SparseVfe many(options);
    many.fit(*kernel, d.X, d.Y);
    expect_same(many, one, 1e-13);
    EXPECT_TRUE(ilosa::testing::MatricesNear(many.inducing_inputs_gradient(),
                                             one.inducing_inputs_gradient(), 1e-13, 1e-13));
  }
}

TEST(SparseVfe, TargetCorrectionsEqualARefit) {
  const Data d = demonstration(70, 11);
  const auto kernel = kernels::make_kernel(kKernel);
  SparseVfeOptions options;
  options.inducing = 10;
  options.chunk_rows = 32;
  SparseVfe corrected(options);
  corrected.fit(*kernel, d.X, d.Y);
  std::mt19937_64 rng(13);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::MatrixXd dY(70, 2);
  for (Eigen::Index i = 0; i < dY.size(); ++i) dY(i) = noise(rng);
  corrected.add_to_targets(dY);
  SparseVfe refit(with_inducing(corrected.inducing_inputs()));
  refit.fit(*kernel, d.X, d.Y + dY);
  expect_same(corrected, refit, 1e-9);
  // A clone is independent of its original.
  auto copy = corrected.clone();
  corrected.add_to_targets(-dY);
  EXPECT_NEAR(copy->log_marginal_likelihood(), refit.log_marginal_likelihood(),
              1e-9 * std::abs(refit.log_marginal_likelihood()));
}

TEST(InducingSelection, SubsampleIsEvenlySpacedAndGreedyPicksDistinctPoints) {
  const Data d = demonstration(101, 14);
  const auto kernel = kernels::make_kernel(kKernel);
  kernel->bind_input_dimension(3);
  EXPECT_EQ(select_inducing_indices("subsample", *kernel, d.X, 5),
            (std::vector<Eigen::Index>{0, 25, 50, 75, 100}));
  EXPECT_EQ(select_inducing_indices("subsample", *kernel, d.X, 500).size(), 101u);
  const auto greedy = select_inducing_indices("greedy-variance", *kernel, d.X, 30);
  EXPECT_EQ(std::set<Eigen::Index>(greedy.begin(), greedy.end()).size(), 30u);
  // Each greedy pick is the training input of largest residual prior variance
  // k(x,x) − k_Zᵀ K_ZZ⁻¹ k_Z given the earlier picks Z (computed here independently).
  for (std::size_t j = 1; j < 8; ++j) {
    const Eigen::MatrixXd Z = gather_rows(d.X, {greedy.begin(), greedy.begin() + j});
    Eigen::MatrixXd Kzz, Kzx;
    kernel->cross(Z, Z, Kzz);
    kernel->cross(Z, d.X, Kzx);
    const Eigen::MatrixXd solved = Kzz.llt().solve(Kzx);
    const Eigen::VectorXd residual =
        kernel->prior_variance() - (Kzx.array() * solved.array()).colwise().sum().transpose();
    Eigen::Index best = 0;
    residual.maxCoeff(&best);
    EXPECT_EQ(greedy[j], best) << "pick " << j;
  }
  EXPECT_THAT(
      [&] { select_inducing_indices("random", *kernel, d.X, 5); },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr(join_names(inducing_selection_names()))));
}

TEST(SparseVfe, RejectsBadInput) {
  const Data d = demonstration(20, 15);
  SparseVfe vfe;
  EXPECT_THAT([&] { vfe.fit(*kernels::make_kernel("const*rbf"), d.X, d.Y); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("white noise")));
  SparseVfeOptions bad;
  bad.inducing = 0;
  EXPECT_THAT([&] { SparseVfe{bad}; },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("inducing must be at least 1")));
  bad.inducing = 4;
  bad.selection = "kmeans";
  EXPECT_THAT([&] { SparseVfe{bad}; },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("'kmeans'")));
}

TEST(SparseVfeTraining, MaximisesTheBoundWithFixedInducingInputs) {
  const Data d = demonstration(150, 17);
  const auto initial = kernels::make_kernel(
      "const(value=0.1,bounds=[0.01,2])*rbf(ard,length_scale=0.5,bounds=[0.05,2])"
      "+white(noise=0.05,bounds=[1e-4,0.1])");
  TrainingOptions options;
  options.regressor = "sparse-vfe";
  options.sparse.inducing = 20;
  options.restarts = 2;
  options.seed = 3;
  const TrainingResult result = train_hyperparameters(*initial, d.X, d.Y, options);
  ASSERT_TRUE(result.usable()) << result.message;
  ASSERT_EQ(result.inducing_inputs.rows(), 20);
  // The reported optimum is the bound of a sparse GP fitted with the same Z, at a stationary
  // point, and above the bound at the initial θ.
  SparseVfe trained(with_inducing(result.inducing_inputs));
  trained.fit(*result.kernel, d.X, d.Y);
  EXPECT_NEAR(trained.log_marginal_likelihood(), result.log_marginal_likelihood,
              1e-9 * std::abs(result.log_marginal_likelihood));
  SparseVfe start(with_inducing(result.inducing_inputs));
  start.fit(*initial, d.X, d.Y);
  EXPECT_GT(result.log_marginal_likelihood, start.log_marginal_likelihood() + 1.0);
  const Eigen::VectorXd g = trained.log_marginal_likelihood_gradient();
  const Eigen::VectorXd theta = result.kernel->log_hyperparameters();
  const Eigen::VectorXd lo = result.kernel->log_lower_bounds(),
                        hi = result.kernel->log_upper_bounds();
  for (Eigen::Index i = 0; i < g.size(); ++i) {
    const bool on_bound = theta(i) <= lo(i) + 1e-6 || theta(i) >= hi(i) - 1e-6;
    if (on_bound) continue;
    EXPECT_LT(std::abs(g(i)), 1e-2 * (1 + std::abs(result.log_marginal_likelihood)))
        << "parameter " << i;
  }
  options.regressor = "fitc";
  EXPECT_THAT(
      [&] { train_hyperparameters(*initial, d.X, d.Y, options); },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr("known: " + join_names(regressor_names()))));
}

TEST(RegressorRegistry, BuildsByNameAndListsTheKnownNames) {
  for (const auto& name : regressor_names()) EXPECT_EQ(make_regressor(name)->name(), name);
  RegressorOptions options;
  options.sparse.inducing = 7;
  auto sparse = make_regressor("sparse-vfe", options);
  EXPECT_EQ(sparse->name(), "sparse-vfe");
  const Data d = demonstration(30, 16);
  sparse->fit(*kernels::make_kernel(kKernel), d.X, d.Y);
  EXPECT_EQ(dynamic_cast<SparseVfe&>(*sparse).inducing_inputs().rows(), 7);
  EXPECT_EQ(make_regressor("exact")->name(), "exact");
  EXPECT_THAT(
      [] { make_regressor("fitc"); },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr("known: " + join_names(regressor_names()))));
}

}  // namespace
}  // namespace ilosa::gp
