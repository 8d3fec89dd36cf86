#include "hyperopt/ceres_lbfgs.hpp"

#include <ceres/types.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

using ::testing::HasSubstr;

TEST(CeresLbfgs, EveryTerminationTypeMapsToAStatus) {
  const auto map = [](ceres::TerminationType type, const std::string& message) {
    return status_from_ceres_termination(type, message);
  };
  EXPECT_EQ(map(ceres::CONVERGENCE, "Function tolerance reached. |cost_change|/cost: 1e-12"),
            Status::converged_function_tolerance);
  EXPECT_EQ(map(ceres::CONVERGENCE, "Parameter tolerance reached. Relative step_norm: 1e-12."),
            Status::converged_parameter_tolerance);
  EXPECT_EQ(map(ceres::CONVERGENCE, "Gradient tolerance reached. Gradient max norm: 0"),
            Status::converged_gradient_tolerance);
  EXPECT_EQ(map(ceres::CONVERGENCE, "something new"), Status::converged);
  EXPECT_EQ(map(ceres::NO_CONVERGENCE, "Maximum number of iterations reached."),
            Status::max_evaluations);
  EXPECT_EQ(map(ceres::NO_CONVERGENCE, "Maximum solver time reached."), Status::max_time);
  EXPECT_EQ(map(ceres::FAILURE, "Numerical failure in line search, failed to find a valid step"),
            Status::line_search_failed);
  EXPECT_EQ(map(ceres::USER_SUCCESS, ""), Status::forced_stop);
  EXPECT_EQ(map(ceres::USER_FAILURE, ""), Status::failure);
  EXPECT_EQ(status_from_ceres_termination(99, ""), Status::failure);
}

TEST(CeresLbfgs, ReportsCeresWordsAndIterations) {
  testing::Rosenbrock f(2);
  const auto s =
      make_ceres_lbfgs()->minimize(f, testing::cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
  EXPECT_THAT(s.message, HasSubstr("Ceres: "));
  EXPECT_EQ(s.optimizer, "ceres-lbfgs");
  EXPECT_GT(s.iterations, 5);
  EXPECT_LT(s.iterations, s.evaluations);
  EXPECT_EQ(s.evaluations, f.calls);
}

TEST(CeresLbfgs, StartsOnABoundFromJustInside) {
  // x0 on a bound has no preimage under the logistic map; the start moves in by the margin.
  testing::Quadratic f(Eigen::Vector2d(0.25, 0.5));
  const Bounds b = testing::cube(2, 0, 1);
  const auto s = make_ceres_lbfgs()->minimize(f, b, Eigen::Vector2d(1.0, 0.0));
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_NEAR(s.initial_value, 0.75 * 0.75 + 0.5 * 0.5, 1e-5);
  EXPECT_NEAR(s.x[0], 0.25, 1e-6);
  EXPECT_NEAR(s.x[1], 0.5, 1e-6);
}

}  // namespace
}  // namespace ilosa::hyperopt
