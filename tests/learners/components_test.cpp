// The pieces of the §4 loop on hand-computed cases.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "learners/feedback_interpretation.hpp"
#include "learners/impedance_shaping.hpp"
#include "learners/orientation.hpp"
#include "learners/stabilizer.hpp"
#include "learners/update_rule.hpp"

namespace ilosa::learners {
namespace {

TEST(FeedbackInterpretation, SmallInputInsideTheLimitMovesTheAttractor) {
  // Δx = 0.01, u = 0.5 → u Δ_lim = 0.02, |0.03| ≤ 0.04 and K = 600 = K_mean: attractor.
  const auto inc = interpret_feedback({0.5, 0, 0}, {0.01, 0, 0}, {600, 600, 600}, 0.04, 600);
  EXPECT_DOUBLE_EQ(inc.attractor_distance_m(0), 0.02);
  EXPECT_EQ(inc.stiffness_n_per_m(0), 0);
  EXPECT_EQ(inc.attractor_distance_m.tail<2>().norm(), 0);
  EXPECT_EQ(inc.stiffness_n_per_m.tail<2>().norm(), 0);
}

TEST(FeedbackInterpretation, InputBeyondTheLimitBecomesStiffness) {
  // Δx = −0.03, u = −0.5: |−0.05| > 0.04 → ΔK = 600 (0.05/0.04 − 1) = 150 (Eq. 5).
  const auto inc = interpret_feedback({0, 0, -0.5}, {0, 0, -0.03}, {600, 600, 600}, 0.04, 600);
  EXPECT_NEAR(inc.stiffness_n_per_m(2), 150, 1e-9);
  EXPECT_EQ(inc.attractor_distance_m(2), 0);
  // (K + ΔK) Δ_lim = K |Δx + uΔ_lim|
  EXPECT_NEAR((600 + inc.stiffness_n_per_m(2)) * 0.04, 600 * 0.05, 1e-9);
}

TEST(FeedbackInterpretation, AboveMeanStiffnessAnyInputIsStiffness) {
  // K = 900 > K_mean: Δx = 0, u = 0.25 → |0.01|/0.04 − 1 = −0.75, ΔK = −675 (softer).
  const auto inc = interpret_feedback({0, 0.25, 0}, {0, 0, 0}, {600, 900, 600}, 0.04, 600);
  EXPECT_NEAR(inc.stiffness_n_per_m(1), -675, 1e-9);
  EXPECT_EQ(inc.attractor_distance_m(1), 0);
}

TEST(FeedbackInterpretation, DeadBand) {
  EXPECT_FALSE(is_feedback({0.05, -0.05, 0}, 0.05));
  EXPECT_TRUE(is_feedback({0, -0.051, 0}, 0.05));
}

TEST(ForceSplit, BelowTheLimitTheStabiliserShiftsTheAttractor) {
  Eigen::Vector3d dx(0.01, 0, 0), k(600, 600, 600);
  split_force(ForceSplit::kSymmetric, {6, 0, 0}, 0.04, dx, k);
  EXPECT_NEAR(dx(0), 0.02, 1e-15);  // 0.01 + 6/600
  EXPECT_EQ(k(0), 600);
}

TEST(ForceSplit, AboveTheLimitTheStiffnessCarriesTheForce) {
  // f = 600·0.035 + 9 = 30 N > 600·0.04 = 24 N → Δx = 0.04, K = 30/0.04 = 750.
  Eigen::Vector3d dx(0.035, 0, 0), k(600, 600, 600);
  split_force(ForceSplit::kOneSided, {9, 0, 0}, 0.04, dx, k);
  EXPECT_DOUBLE_EQ(dx(0), 0.04);
  EXPECT_NEAR(k(0), 750, 1e-9);
}

TEST(ForceSplit, NegativeForceOnlySaturatesInTheSymmetricSplit) {
  Eigen::Vector3d dx1(-0.035, 0, 0), k1(600, 600, 600);
  split_force(ForceSplit::kSymmetric, {-9, 0, 0}, 0.04, dx1, k1);
  EXPECT_DOUBLE_EQ(dx1(0), -0.04);
  EXPECT_NEAR(k1(0), 750, 1e-9);
  // The public code's one-sided split leaves the attractor beyond the limit instead.
  Eigen::Vector3d dx2(-0.035, 0, 0), k2(600, 600, 600);
  split_force(ForceSplit::kOneSided, {-9, 0, 0}, 0.04, dx2, k2);
  EXPECT_NEAR(dx2(0), -0.05, 1e-15);
  EXPECT_EQ(k2(0), 600);
}

TEST(ForceSplit, TheForceIsKeptAndTheAttractorBounded) {
  for (int i = -20; i <= 20; ++i) {
    const double f_stable = 1.5 * i;
    Eigen::Vector3d dx(0.002 * i, -0.04, 0.04), k(300 + 10 * i + 200, 600, 1200);
    const Eigen::Vector3d force_before = k.cwiseProduct(dx) + Eigen::Vector3d::Constant(f_stable);
    split_force(ForceSplit::kSymmetric, Eigen::Vector3d::Constant(f_stable), 0.04, dx, k);
    EXPECT_LE(dx.cwiseAbs().maxCoeff(), 0.04 + 1e-15);
    EXPECT_TRUE(k.cwiseProduct(dx).isApprox(force_before, 1e-12));
  }
}

TEST(StiffnessModulation, Eq7) {
  EXPECT_EQ(uncertainty_stiffness_factor(0.5, 1.0, 0.99), 1.0);
  EXPECT_EQ(uncertainty_stiffness_factor(0.99, 1.0, 0.99), 1.0);
  EXPECT_NEAR(uncertainty_stiffness_factor(0.995, 1.0, 0.99), 0.5, 1e-12);
  EXPECT_EQ(uncertainty_stiffness_factor(1.0, 1.0, 0.99), 0.0);
  EXPECT_NEAR(uncertainty_stiffness_factor(0.25, 1.0, 0.0), 0.75, 1e-15);
}

TEST(SaturatedSlerp, StepsAtMostTheMaximumAngle) {
  const Eigen::Vector4d q1(1, 0, 0, 0);
  const double half = 0.8;  // quaternion angle θ = arccos|q1·q2| = half of the rotation angle
  const Eigen::Vector4d q2(std::cos(half), 0, 0, std::sin(half));
  const double max_angle = 0.1 * M_PI / 2;
  const Eigen::Vector4d q = saturated_slerp(q1, q2, max_angle);
  EXPECT_NEAR(q.norm(), 1, 1e-12);
  EXPECT_NEAR(std::acos(q.dot(q1)), max_angle, 1e-12);
  EXPECT_NEAR(std::acos(q.dot(q2)), half - max_angle, 1e-12);
  // Within reach the goal itself, flipped to the current hemisphere.
  const Eigen::Vector4d near(std::cos(0.1), 0, std::sin(0.1), 0);
  EXPECT_TRUE(saturated_slerp(q1, -near, max_angle).isApprox(near, 1e-15));
}

TEST(UpdateRules, RegistryListsTheKnownNames) {
  try {
    make_update_rule("dagger");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("known: " + join_names(update_rule_names())));
  }
  try {
    make_stabilizer("spring");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("known: " + join_names(stabilizer_names())));
  }
}

TEST(UpdateRules, KernelScaledAddsEpsilonTimesKStarOverPriorVariance) {
  const Eigen::Vector3d k(0.5, 0.25, 0.0), a = Eigen::Vector3d::Zero();
  const CorrectionContext context{k, a, 2.0};
  Eigen::MatrixXd dY(3, 2);
  make_update_rule("kernel-scaled")->target_change(context, Eigen::Vector2d(4, -8), dY);
  Eigen::MatrixXd expected(3, 2);
  expected << 1, -2, 0.5, -1, 0, 0;
  EXPECT_TRUE(dY.isApprox(expected));
}

TEST(UpdateRules, PseudoInverseOfARowAndItsClip) {
  const Eigen::Vector2d k = Eigen::Vector2d::Zero(), a(0.3, 0.4);  // |a|² = 0.25
  const CorrectionContext context{k, a, 1.0};
  Eigen::MatrixXd dY(2, 1);
  make_update_rule("pseudo-inverse")->target_change(context, Eigen::VectorXd::Constant(1, 1.0), dY);
  EXPECT_NEAR(dY(0, 0), 1.2, 1e-15);  // a⁺ = aᵀ/|a|²
  EXPECT_NEAR(dY(1, 0), 1.6, 1e-15);
  EXPECT_NEAR(a.dot(dY.col(0)), 1.0, 1e-15);  // A A⁺ = 1
  make_update_rule("pseudo-inverse", {true})
      ->target_change(context, Eigen::VectorXd::Constant(1, 1.0), dY);
  EXPECT_EQ(dY(0, 0), 1.0);
  EXPECT_EQ(dY(1, 0), 1.0);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  make_update_rule("pseudo-inverse")
      ->target_change({k, zero, 1.0}, Eigen::VectorXd::Constant(1, 1.0), dY);
  EXPECT_EQ(dY.norm(), 0);
  EXPECT_TRUE(make_update_rule("aggregate")->always_adds_points());
}

}  // namespace
}  // namespace ilosa::learners
