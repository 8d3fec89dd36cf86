// The compact regressor (Wendland kernel, sparse K factorised by CHOLMOD) against a dense exact GP
// with the same kernel; the stochastic trace term of its gradient against its stated error; the
// local variance approximation's accuracy; appends and corrections against refits; the grid.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "common/errors.hpp"
#include "gp/compact_gp.hpp"
#include "gp/exact_gp.hpp"
#include "gp/neighbour_grid.hpp"
#include "gp/training.hpp"
#include "kernels/kernel_registry.hpp"
#include "sparse_test_data.hpp"
#include "test_support/finite_difference.hpp"

namespace ilosa::gp {
namespace {

using testdata::Data;
using testdata::helix;

const char* kKernel = "const(value=0.5)*wendland(ard,length_scale=0.25)+white(noise=0.01)";

TEST(NeighbourGrid, FindsExactlyThePointsInsideTheScaledUnitBall) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd X(300, 3);
  for (Eigen::Index i = 0; i < X.size(); ++i) X(i) = u(rng);
  const Eigen::Vector3d scale(0.3, 0.2, 0.5);
  NeighbourGrid grid;
  grid.build(X.topRows(200), scale);
  for (Eigen::Index i = 200; i < 300; ++i) grid.add(X.row(i).transpose());  // merges the tail
  std::vector<Eigen::Index> found;
  for (int q = 0; q < 50; ++q) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    grid.query(x, found);
    std::vector<Eigen::Index> expected;
    for (Eigen::Index i = 0; i < 300; ++i)
      if ((X.row(i).transpose() - x).cwiseQuotient(scale).squaredNorm() < 1) expected.push_back(i);
    EXPECT_EQ(found, expected) << "query " << q;
  }
  EXPECT_EQ(grid.size(), 300);
}

TEST(NeighbourGrid, FindsNeighboursOfAPointAHairBelowACellBoundary) {
  // A demonstration recorded y = -1.6e-18 m: its scaled coordinate -5e-18 lies in cell -1, and
  // probing at s + 1 rounded to exactly 1.0 (cell 1), so the neighbours in cell 0 were missed
  // (the compact GP's K was then not positive definite).
  Eigen::MatrixXd X(3, 2);
  X << 0.0, -1.6e-18,  //
      0.0, 0.1,        // in cell 0 of y (scale 0.3)
      0.0, -0.1;       // in cell -1
  NeighbourGrid grid;
  grid.build(X, Eigen::Vector2d(0.3, 0.3));
  std::vector<Eigen::Index> found;
  grid.query(X.row(0).transpose(), found);
  EXPECT_EQ(found, (std::vector<Eigen::Index>{0, 1, 2}));
  grid.query(Eigen::Vector2d(0.0, 1e-18), found);  // just above the boundary
  EXPECT_EQ(found, (std::vector<Eigen::Index>{0, 1, 2}));
}

TEST(CompactGp, EqualsADenseExactGpWithTheSameWendlandKernel) {
  const Data d = helix(150, 1);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  CompactGp compact;
  compact.fit(*kernel, d.X, d.Y);
  EXPECT_LT(compact.kernel_nonzeros(), 150 * 151 / 2);  // K is sparse here
  EXPECT_NEAR(compact.log_marginal_likelihood(), exact.log_marginal_likelihood(),
              1e-8 * std::abs(exact.log_marginal_likelihood()));
  const Eigen::MatrixXd X_star = helix(40, 2).X;
  BatchPrediction pc, pe;
  compact.predict(X_star, pc, false);
  exact.predict(X_star, pe, false);
  EXPECT_TRUE(ilosa::testing::MatricesNear(pc.mean, pe.mean, 1e-8));
  Eigen::VectorXd c(150), c_exact(150);
  compact.mean_weights(X_star.row(3).transpose(), c);
  exact.mean_weights(X_star.row(3).transpose(), c_exact);
  EXPECT_TRUE(ilosa::testing::MatricesNear(c, c_exact, 1e-8));
  EXPECT_NEAR(compact.observation_noise(), exact.observation_noise(), 1e-15);
}

// The local variance conditions on the samples inside x's support only: never below the exact
// variance, and on this problem within 2 % of the prior variance of it (measured: see the
// docs). Its gradient is the gradient of that local variance (central differences, 1e-6).
TEST(CompactGp, LocalVarianceIsAnUpperBoundCloseToTheExactVariance) {
  const Data d = helix(150, 4);
  const auto kernel = kernels::make_kernel(kKernel);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  CompactGp compact;
  compact.fit(*kernel, d.X, d.Y);
  const Eigen::MatrixXd X_star = helix(60, 5).X;
  BatchPrediction pc, pe;
  compact.predict(X_star, pc, true);
  exact.predict(X_star, pe, true);
  const Eigen::ArrayXd difference = (pc.latent_variance - pe.latent_variance).array();
  EXPECT_GE(difference.minCoeff(), -1e-12);
  EXPECT_LT(difference.maxCoeff(), 0.02 * kernel->prior_variance());
  auto p = compact.make_point_prediction();
  auto pp = compact.make_point_prediction();
  const Eigen::Vector3d x = X_star.row(7).transpose();
  compact.predict_point(x, p);
  for (int dim = 0; dim < 3; ++dim) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h(dim) = 1e-6;
    compact.predict_point(x + h, pp);
    const double plus = pp.latent_variance;
    compact.predict_point(x - h, pp);
    const double numeric = (plus - pp.latent_variance) / 2e-6;
    EXPECT_NEAR(p.variance_gradient(dim), numeric, 1e-6 * (1 + std::abs(numeric)));
  }
}

// The θ-gradient: data term exact, trace term a Hutchinson estimate with S probes whose
// standard deviation is σ = (P/2) √(2 Σ_{i≠j} A_ij² / S), A = sym(K⁻¹ ∂K) (computed densely
// here). Asserted: |compact − exact| ≤ 5σ per parameter (a 5σ event has probability < 1e-6),
// and with 16× the probes the error shrinks.
TEST(CompactGp, GradientIsWithinItsStochasticErrorOfTheExactGradient) {
  const Data d = helix(120, 6);
  const auto kernel = kernels::make_kernel(kKernel);
  kernel->bind_input_dimension(3);
  ExactGp exact;
  exact.fit(*kernel, d.X, d.Y);
  const Eigen::VectorXd reference = exact.log_marginal_likelihood_gradient();
  // Central differences of the (exact) compact evidence, h = 1e-5, confirm the reference.
  const Eigen::VectorXd theta = kernel->log_hyperparameters();
  const Eigen::VectorXd numeric = ilosa::testing::central_difference_gradient(
      [&](const Eigen::VectorXd& t) {
        kernel->set_log_hyperparameters(t);
        CompactGp gp;
        gp.fit(*kernel, d.X, d.Y);
        return gp.log_marginal_likelihood();
      },
      theta, 1e-5);
  for (Eigen::Index i = 0; i < theta.size(); ++i)
    EXPECT_NEAR(reference(i), numeric(i), 1e-5 * (1 + std::abs(numeric(i))));
  kernel->set_log_hyperparameters(theta);
  Eigen::MatrixXd K;
  kernel->gram(d.X, K);
  K.diagonal().array() += 1e-10;
  const Eigen::LLT<Eigen::MatrixXd> llt(K);
  std::vector<Eigen::MatrixXd> dK;
  kernel->gram_gradients(d.X, dK);
  Eigen::VectorXd sigma(theta.size());
  for (std::size_t i = 0; i < dK.size(); ++i) {
    Eigen::MatrixXd A = llt.solve(dK[i]);
    A = (0.5 * (A + A.transpose())).eval();
    A.diagonal().setZero();
    sigma(static_cast<Eigen::Index>(i)) = 0.5 * 2.0 * std::sqrt(2.0 * A.squaredNorm());
  }
  double previous = std::numeric_limits<double>::infinity();
  for (const int probes : {64, 1024}) {
    CompactGpOptions options;
    options.trace_probes = probes;
    CompactGp compact(options);
    compact.fit(*kernel, d.X, d.Y);
    const Eigen::VectorXd error = compact.log_marginal_likelihood_gradient() - reference;
    const Eigen::VectorXd bound = 5.0 * sigma / std::sqrt(static_cast<double>(probes));
    for (Eigen::Index i = 0; i < error.size(); ++i)
      EXPECT_LE(std::abs(error(i)), bound(i)) << "probes " << probes << " parameter " << i;
    EXPECT_LT(error.norm(), previous);
    previous = error.norm();
  }
}

TEST(CompactGp, AppendsAndCorrectionsEqualARefit) {
  const Data d = helix(100, 7);
  const auto kernel = kernels::make_kernel(kKernel);
  CompactGp changed;
  changed.fit(*kernel, d.X.topRows(80), d.Y.topRows(80));
  for (int i = 80; i < 100; ++i) changed.append(d.X.row(i).transpose(), d.Y.row(i).transpose());
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::MatrixXd dY(100, 2);
  for (Eigen::Index i = 0; i < dY.size(); ++i) dY(i) = noise(rng);
  changed.add_to_targets(dY);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(100, -1, 1);
  const Eigen::Vector2d e(0.02, -0.03), dy(0.2, 0.1);
  changed.add_rank_one_to_targets(w, e);
  changed.add_to_target_row(42, dy);
  Eigen::MatrixXd Y = d.Y + dY + w * e.transpose();
  Y.row(42) += dy.transpose();
  CompactGp refit;
  refit.fit(*kernel, d.X, Y);
  testdata::expect_same(changed, refit, 1e-9);
}

TEST(CompactGp, TrainsOnItsOwnLikelihoodToTheExactOptimum) {
  // `regressor: compact` trains on the compact GP's likelihood (log det from the CHOLMOD factor,
  // the seeded trace-estimate gradient); its optimum's exact LML must come within 5e-3 relative
  // of training the dense exact GP with the same kernel. The gradient is an estimate, so L-BFGS
  // stops early (line search failed): measured 512.98 against 513.98 here (2e-3).
  const Data d = helix(150, 1);
  const auto kernel = kernels::make_kernel(
      "const(value=0.5,bounds=[0.05,5])*wendland(ard,length_scale=0.25,bounds=[0.1,1])"
      "+white(noise=0.01,bounds=[0.001,0.1])");
  TrainingOptions options;
  options.restarts = 1;
  options.regressor = "exact";
  const TrainingResult exact = train_hyperparameters(*kernel, d.X, d.Y, options);
  options.regressor = "compact";
  const TrainingResult compact = train_hyperparameters(*kernel, d.X, d.Y, options);
  ASSERT_TRUE(std::isfinite(compact.log_marginal_likelihood));
  ExactGp check;
  check.fit(*compact.kernel, d.X, d.Y);
  EXPECT_NEAR(check.log_marginal_likelihood(), exact.log_marginal_likelihood,
              5e-3 * std::abs(exact.log_marginal_likelihood));
}

TEST(CompactGp, RejectsAKernelWithoutCompactSupport) {
  const Data d = helix(20, 9);
  CompactGp compact;
  EXPECT_THROW(compact.fit(*kernels::make_kernel("ilosa"), d.X, d.Y), InvalidInput);
  EXPECT_THROW(compact.fit(*kernels::make_kernel("wendland+const"), d.X, d.Y), InvalidInput);
  CompactGpOptions bad;
  bad.trace_probes = 0;
  EXPECT_THROW(CompactGp{bad}, InvalidInput);
}

}  // namespace
}  // namespace ilosa::gp
