// Euler roll-outs: the stopping rule near the goal, the step budget, the convergence map.
#include <gtest/gtest.h>

#include "lasa/rollout.hpp"

namespace {

using ilosa::lasa::rollout;

TEST(LasaRollout, StopsWithinTheToleranceOfTheGoal) {
  // ẋ = −x / 0.3 s from (50, 20) mm: it enters the 0.5 mm ball well within the budget and stops
  // at the first point inside, so the point before it is still outside.
  const auto field = [](const Eigen::Vector2d& x) -> Eigen::Vector2d { return -x / 0.3; };
  const double tolerance = 5e-4;
  const auto r =
      rollout(field, Eigen::Vector2d(0.05, 0.02), 0.005, 5000, Eigen::Vector2d::Zero(), tolerance);
  ASSERT_TRUE(r.reached_goal);
  const Eigen::Index last = r.positions.rows() - 1;
  EXPECT_LE(r.positions.row(last).norm(), tolerance);
  EXPECT_GT(r.positions.row(last - 1).norm(), tolerance);
  EXPECT_LT(last, 5000);
  EXPECT_DOUBLE_EQ(r.positions(0, 0), 0.05);
  // Each step is x ← (1 − dt/τ) x.
  EXPECT_NEAR(r.positions(1, 0), 0.05 * (1 - 0.005 / 0.3), 1e-15);
}

TEST(LasaRollout, RunsTheWholeBudgetWhenTheGoalIsNotReached) {
  const auto still = [](const Eigen::Vector2d&) -> Eigen::Vector2d {
    return Eigen::Vector2d::Zero();
  };
  const auto r = rollout(still, Eigen::Vector2d(0.01, 0), 0.01, 37, Eigen::Vector2d::Zero(), 5e-4);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.positions.rows(), 38);
  // 1.5 × a 999-step demonstration: 1498 steps, not one fewer from rounding.
  EXPECT_EQ(ilosa::lasa::rollout_steps(999 * 0.002454, 0.002454, 1.5), 1498);
}

TEST(LasaRollout, ConvergenceMapCountsTheStartsThatArrive) {
  const auto stable = [](const Eigen::Vector2d& x) -> Eigen::Vector2d { return -x / 0.2; };
  const auto still = [](const Eigen::Vector2d&) -> Eigen::Vector2d {
    return Eigen::Vector2d::Zero();
  };
  const Eigen::Vector2d lower(0.01, 0.01), upper(0.05, 0.04);
  const auto all = ilosa::lasa::convergence_map(stable, lower, upper, 4, 0.01, 1000,
                                                Eigen::Vector2d::Zero(), 5e-4);
  EXPECT_EQ(all.reached.size(), 16u);
  EXPECT_DOUBLE_EQ(all.fraction(), 1.0);
  const Eigen::MatrixXd s = all.starts();
  EXPECT_DOUBLE_EQ(s(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(s(3, 0), 0.05);  // x fastest
  EXPECT_DOUBLE_EQ(s(15, 1), 0.04);
  const auto none = ilosa::lasa::convergence_map(still, lower, upper, 4, 0.01, 1000,
                                                 Eigen::Vector2d::Zero(), 5e-4);
  EXPECT_DOUBLE_EQ(none.fraction(), 0.0);
}

}  // namespace
