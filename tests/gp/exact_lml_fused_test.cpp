// The fused path of the training objective (gp/exact_lml.hpp) for kernels c · f(r²) + σ² δ:
// which kernels take it, that it gives the kernel interface's value and gradient (the reference
// path), that its gradient matches central differences, and that a reused workspace changes
// nothing.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gp/exact_lml.hpp"
#include "kernels/kernel_registry.hpp"
#include "kernels/scaled_distance_form.hpp"
#include "test_support/finite_difference.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::gp {
namespace {

// A LASA-like training set: samples along three noisy 2-D curves converging to the origin, with
// velocities pointing along them (m, m/s).
void curves(int per_curve, Eigen::MatrixXd& X, Eigen::MatrixXd& Y) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);
  X.resize(3 * per_curve, 2);
  Y.resize(3 * per_curve, 2);
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < per_curve; ++i) {
      const double s = 1.0 - static_cast<double>(i) / per_curve;
      const double a = 0.5 * c + 2.0 * s;
      const int row = c * per_curve + i;
      X(row, 0) = 0.1 * s * std::cos(a) + noise(rng);
      X(row, 1) = 0.1 * s * std::sin(a) + noise(rng);
      Y(row, 0) = -0.05 * std::cos(a) + noise(rng);
      Y(row, 1) = -0.05 * std::sin(a) + noise(rng);
    }
  }
}

TEST(ScaledDistanceForm, RecognisesScaledDistanceKernelsWithOptionalNoise) {
  struct Case {
    const char* spec;
    int length, scale, noise;
  };
  for (const Case& c :
       {Case{"const*matern32(ard)+white", 1, 0, 3}, Case{"matern32(ard)*const+white", 0, 2, 3},
        Case{"white+const*rbf(ard)", 2, 1, 0}, Case{"matern52+white", 0, -1, 1},
        Case{"const*rbf", 1, 0, -1}, Case{"wendland(ard)", 0, -1, -1},
        Case{"white+matern52(ard)*const", 1, 3, 0}, Case{"(const*rbf)+white", 1, 0, 2}}) {
    SCOPED_TRACE(c.spec);
    auto kernel = kernels::make_kernel(c.spec);
    kernel->bind_input_dimension(2);
    const auto form = kernels::match_scaled_distance(*kernel);
    ASSERT_TRUE(form.has_value());
    EXPECT_EQ(form->length_scale_index, c.length);
    EXPECT_EQ(form->scale_index, c.scale);
    EXPECT_EQ(form->noise_index, c.noise);
  }
  for (const char* spec : {"const*rq+white", "rbf+matern32", "rbf*matern32+white", "const+white",
                           "const*rbf+white+white", "(const+white)*rbf", "const", "white",
                           "const*white", "white+white", "const*const*rbf", "rbf*rbf", "white*rbf",
                           "(const*rbf+white)*const", "const*(rbf+white)"}) {
    SCOPED_TRACE(spec);
    auto kernel = kernels::make_kernel(spec);
    kernel->bind_input_dimension(2);
    EXPECT_FALSE(kernels::match_scaled_distance(*kernel).has_value());
  }
}

class FusedLml : public ::testing::TestWithParam<std::string> {};

// Same K (so the same value to round-off in the log-determinant) and the same gradient as the
// kernel interface, at random θ across bounds that keep K well conditioned: 1e-12 relative for
// the value, 1e-9 relative (+1e-9 absolute) for the gradient (sums in another order).
TEST_P(FusedLml, EqualsTheReferencePath) {
  Eigen::MatrixXd X, Y;
  curves(40, X, Y);
  auto kernel = kernels::make_kernel(GetParam());
  kernel->bind_input_dimension(2);
  ASSERT_TRUE(kernels::match_scaled_distance(*kernel).has_value());
  const Eigen::VectorXd lo = kernel->log_lower_bounds(), hi = kernel->log_upper_bounds();
  std::mt19937_64 rng(11);
  ExactLmlWorkspace workspace;
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::VectorXd theta(lo.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    kernel->set_log_hyperparameters(theta);
    SCOPED_TRACE(kernel->to_string());
    Eigen::VectorXd fused, reference;
    const double f = exact_log_marginal_likelihood(*kernel, X, Y, {}, &fused, nullptr, &workspace);
    const double r = exact_log_marginal_likelihood_reference(*kernel, X, Y, {}, &reference);
    EXPECT_NEAR(f, r, 1e-12 * std::abs(r));
    EXPECT_TRUE(ilosa::testing::MatricesNear(fused, reference, 1e-9, 1e-9));
    // The value-only call agrees with the one that also computed the gradient (to round-off:
    // Eigen evaluates a few entries of a segment with the scalar exp instead of the packet one,
    // and which ones depends on the destination's alignment).
    EXPECT_NEAR(exact_log_marginal_likelihood(*kernel, X, Y, {}, nullptr, nullptr, &workspace), f,
                1e-12 * std::abs(f));
  }
}

// Central differences with step 1e-5 in log θ: truncation O(h²) and round-off |LML|·1e-16/h are
// below 1e-7 of the gradient's scale here; tolerance 1e-5 relative + 1e-5 absolute.
TEST_P(FusedLml, GradientMatchesCentralDifferences) {
  Eigen::MatrixXd X, Y;
  curves(30, X, Y);
  auto kernel = kernels::make_kernel(GetParam());
  kernel->bind_input_dimension(2);
  const Eigen::VectorXd lo = kernel->log_lower_bounds(), hi = kernel->log_upper_bounds();
  std::mt19937_64 rng(5);
  constexpr double kStep = 1e-5;
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd theta(lo.size());
    for (Eigen::Index i = 0; i < theta.size(); ++i)
      theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
    kernel->set_log_hyperparameters(theta);
    SCOPED_TRACE(kernel->to_string());
    Eigen::VectorXd analytic;
    exact_log_marginal_likelihood(*kernel, X, Y, {}, &analytic);
    const Eigen::VectorXd numeric = ilosa::testing::central_difference_gradient(
        [&](const Eigen::VectorXd& t) {
          kernel->set_log_hyperparameters(t);
          return exact_log_marginal_likelihood(*kernel, X, Y, {}, nullptr);
        },
        theta, kStep);
    EXPECT_TRUE(ilosa::testing::MatricesNear(analytic, numeric, 1e-5, 1e-5))
        << "analytic " << analytic.transpose() << "\nnumeric  " << numeric.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, FusedLml,
    ::testing::Values(
        "const(value=0.01,bounds=[1e-4,1])*matern32(ard,length_scale=0.1,bounds=[0.01,1])+white("
        "noise=1e-3,bounds=[1e-5,1e-2])",
        "matern32(ard,length_scale=0.1,bounds=[0.01,1])*const(value=0.01,bounds=[1e-4,1])+white("
        "noise=1e-3,bounds=[1e-5,1e-2])",
        "white(noise=1e-3,bounds=[1e-5,1e-2])+const(value=0.01,bounds=[1e-4,1])*rbf(ard,length_"
        "scale=0.1,bounds=[0.02,1])",
        "const(value=0.01,bounds=[1e-4,1])*matern52(length_scale=0.1,bounds=[0.02,1])+white(noise="
        "1e-3,bounds=[1e-5,1e-2])",
        "wendland(ard,length_scale=0.3,bounds=[0.1,1])+white(noise=1e-3,bounds=[1e-5,1e-2])"));

// A workspace carried across evaluations (and across a change of N) gives the same numbers,
// bit for bit, as a fresh one.
TEST(FusedLml, AReusedWorkspaceChangesNothing) {
  Eigen::MatrixXd X, Y, X_small, Y_small;
  curves(30, X, Y);
  curves(12, X_small, Y_small);
  auto kernel = kernels::make_kernel("const*matern32(ard)+white");
  kernel->bind_input_dimension(2);
  Eigen::VectorXd theta(4);
  theta << std::log(1e-3), std::log(0.05), std::log(0.03), std::log(1e-5);
  kernel->set_log_hyperparameters(theta);
  ExactLmlWorkspace workspace;
  Eigen::VectorXd g_fresh, g_reused;
  exact_log_marginal_likelihood(*kernel, X_small, Y_small, {}, &g_reused, nullptr, &workspace);
  exact_log_marginal_likelihood(*kernel, X, Y, {}, &g_reused, nullptr, &workspace);
  const double reused =
      exact_log_marginal_likelihood(*kernel, X, Y, {}, &g_reused, nullptr, &workspace);
  const double fresh = exact_log_marginal_likelihood(*kernel, X, Y, {}, &g_fresh);
  EXPECT_EQ(reused, fresh);
  EXPECT_EQ(g_reused, g_fresh);
}

}  // namespace
}  // namespace ilosa::gp
