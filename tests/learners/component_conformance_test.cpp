// The update-rule and stabiliser conformance suites: every registered rule and stabiliser (the
// names come from the registries, so one added from outside is tested too) against the contract
// of its interface in update_rule.hpp and stabilizer.hpp.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "common/errors.hpp"
#include "extending/half_step_rule.hpp"
#include "extending/variance_scaled_stabilizer.hpp"
#include "gp/regressor_registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/stabilizer.hpp"
#include "learners/update_rule.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::learners {
namespace {

constexpr std::uint64_t kSeed = 1802;

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

// A context of N samples as the learner builds it: k* of an RBF, A = (K + σ²I)⁻¹k*.
struct Context {
  Eigen::MatrixXd K;
  Eigen::VectorXd k_star, weights;
  double prior = 0;
};

Context random_context(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(-0.2, 0.2);
  Eigen::MatrixXd X(n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j) X(i, j) = uniform(rng);
  const Eigen::Vector3d x(uniform(rng), uniform(rng), uniform(rng));
  auto kernel = kernels::make_kernel("const(value=0.01)*rbf(length_scale=0.1)+white(noise=2e-4)");
  Context c;
  kernel->gram(X, c.K);
  c.k_star.resize(n);
  kernel->cross_point(x, X, c.k_star, nullptr);
  c.weights = c.K.ldlt().solve(c.k_star);
  c.prior = kernel->prior_variance() + kernel->noise_variance();
  return c;
}

// A user's own rule and stabiliser, the worked examples of docs/extending.md, registered from
// outside the library: the suites below run on them as on the library's own. This runs before
// the suites list the names (static initialisation in the order written).
[[maybe_unused]] const bool kUserComponentsRegistered = [] {
  user_rules::register_half_step_rule();
  user_stabilizers::register_variance_scaled_stabilizer();
  return true;
}();

class UpdateRuleConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(UpdateRuleConformance, NameAndRankOneFormsAgreeWithTheTargetChange) {
  std::mt19937_64 rng(kSeed);
  for (const bool clip : {false, true}) {
    const auto rule = make_update_rule(GetParam(), {clip});
    EXPECT_EQ(rule->name(), GetParam());
    for (const int n : {1, 7, 40}) {
      SCOPED_TRACE("seed " + std::to_string(kSeed) + ", N = " + std::to_string(n));
      Context c = random_context(n, rng);
      // A rule that does not read the posterior weights must not need them (NaN shows a read).
      if (!rule->uses_posterior_weights())
        c.weights.setConstant(std::numeric_limits<double>::quiet_NaN());
      const CorrectionContext context{c.k_star, c.weights, c.prior};
      const Eigen::VectorXd epsilon =
          (Eigen::VectorXd(6) << 0.01, -0.02, 0.005, 100, 0, -50).finished();
      Eigen::MatrixXd dY(n, 6);
      rule->target_change(context, epsilon, dY);
      EXPECT_TRUE(dY.allFinite());
      if (rule->always_adds_points()) continue;
      Eigen::VectorXd w(n);
      if (rule->target_direction(context, w)) {
        EXPECT_TRUE(ilosa::testing::MatricesNear(dY, w * epsilon.transpose(), 1e-15, 1e-12));
        // The solved direction is K⁻¹w, with K the (noisy) kernel matrix whose solve of k* the
        // context carries as its posterior weights.
        const Eigen::VectorXd weights = c.K.ldlt().solve(c.k_star);
        const CorrectionContext solvable{c.k_star, weights, c.prior};
        Eigen::VectorXd solved(n);
        if (rule->solved_direction(solvable, solved)) {
          EXPECT_TRUE(ilosa::testing::MatricesNear(solved, c.K.ldlt().solve(w), 1e-9, 1e-7));
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, UpdateRuleConformance,
                         ::testing::ValuesIn(update_rule_names()), test_name);

class StabilizerConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(StabilizerConformance, CalibratesToAFiniteGainWhoseForceStaysBounded) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> uniform(-0.15, 0.15);
  Eigen::MatrixXd X(30, 3), Y = Eigen::MatrixXd::Zero(30, 6);
  for (int i = 0; i < 30; ++i) X.row(i) << 0.01 * i, uniform(rng) * 0.1, 0.3;
  auto kernel = kernels::make_kernel("ilosa");
  kernel->bind_input_dimension(3);
  for (const std::string& regressor : {std::string("exact"), std::string("sparse-vfe")}) {
    SCOPED_TRACE(regressor + ", seed " + std::to_string(kSeed));
    auto gp = gp::make_regressor(regressor);
    gp->fit(*kernel, X, Y);
    auto stabilizer = make_stabilizer(GetParam());
    EXPECT_EQ(stabilizer->name(), GetParam());
    constexpr double kMaxForce = 20;
    stabilizer->calibrate(*gp, kMaxForce);
    const double gain = stabilizer->gain();
    EXPECT_TRUE(std::isfinite(gain) && gain >= 0) << gain;
    // A saved gain restores the same stabiliser.
    auto restored = make_stabilizer(GetParam());
    restored->set_gain(gain);
    EXPECT_EQ(restored->gain(), gain);
    auto p = gp->make_point_prediction();
    for (int trial = 0; trial < 20; ++trial) {
      gp->predict_point(Eigen::Vector3d(uniform(rng) + 0.15, uniform(rng), 0.3 + uniform(rng)), p);
      const Eigen::Vector3d f = stabilizer->force(p);
      EXPECT_TRUE(f.allFinite());
      EXPECT_EQ(f, restored->force(p));
    }
    EXPECT_THROW(stabilizer->set_gain(std::numeric_limits<double>::quiet_NaN()), InvalidInput);
    EXPECT_THROW(stabilizer->set_gain(-1), InvalidInput);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, StabilizerConformance,
                         ::testing::ValuesIn(stabilizer_names()), test_name);

}  // namespace
}  // namespace ilosa::learners
