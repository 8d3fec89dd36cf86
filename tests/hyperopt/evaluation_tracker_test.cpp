#include "hyperopt/evaluation_tracker.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

using testing::cube;
using testing::kInf;
using testing::Quadratic;
using testing::WithInfeasibleRegion;
using Outcome = EvaluationTracker::Outcome;
using StopReason = EvaluationTracker::StopReason;
using ::testing::HasSubstr;

// The tests' objective: (x0 − 0.5)² + (x1 − 0.5)² on [0, 1]², infeasible where x0 > 0.9.
struct Fixture {
  Fixture()
      : quadratic(Eigen::Vector2d(0.5, 0.5)),
        f(quadratic, [](const auto& x) { return x[0] > 0.9; }) {}
  Quadratic quadratic;
  WithInfeasibleRegion f;
  Bounds bounds = cube(2, 0, 1);
};

Outcome eval(EvaluationTracker& t, Eigen::Vector2d x, double* value, Eigen::Vector2d* g) {
  return t.evaluate(x.data(), value, g->data());
}

TEST(EvaluationTracker, KeepsTheBestFeasiblePointAndCountsEveryCall) {
  Fixture fx;
  OptimizerOptions options;
  options.gradient_tolerance = 0;
  EvaluationTracker t(fx.f, fx.bounds, options);
  double value = -1;
  Eigen::Vector2d g;
  EXPECT_EQ(eval(t, {0.0, 0.5}, &value, &g), Outcome::feasible);
  EXPECT_DOUBLE_EQ(value, 0.25);
  EXPECT_DOUBLE_EQ(g[0], -1.0);
  EXPECT_EQ(eval(t, {0.95, 0.5}, &value, &g), Outcome::infeasible);
  EXPECT_DOUBLE_EQ(value, 0.25) << "an infeasible call writes nothing";
  EXPECT_EQ(eval(t, {0.25, 0.5}, &value, &g), Outcome::feasible);
  EXPECT_EQ(eval(t, {0.75, 0.5}, &value, &g), Outcome::feasible);  // same value: earlier wins
  EXPECT_EQ(eval(t, {0.5, 1.0}, &value, &g), Outcome::feasible);   // worse
  EXPECT_EQ(t.evaluations(), 5);
  EXPECT_DOUBLE_EQ(t.best_value(), 0.0625);
  EXPECT_EQ(t.best_x(), Eigen::Vector2d(0.25, 0.5));
  const auto s = t.summary(Eigen::Vector2d::Zero());
  EXPECT_EQ(s.evaluations, 5);
  EXPECT_EQ(s.infeasible_evaluations, 1);
  EXPECT_EQ(s.x, Eigen::Vector2d(0.25, 0.5));
  EXPECT_DOUBLE_EQ(s.projected_gradient_norm, 0.5);
  EXPECT_FALSE(t.stop_requested());
}

TEST(EvaluationTracker, NanValuesAndNonFiniteGradientsAreInfeasible) {
  Quadratic q(Eigen::Vector2d(0.5, 0.5));
  WithInfeasibleRegion nan_valued(
      q, [](const auto&) { return true; }, std::nan(""));
  EvaluationTracker t(nan_valued, cube(2, 0, 1), OptimizerOptions());
  double value = 0;
  Eigen::Vector2d g;
  EXPECT_EQ(eval(t, {0.1, 0.1}, &value, &g), Outcome::infeasible);

  // An objective that forgets to write a gradient entry (the tracker pre-fills NaN).
  struct Forgetful final : Objective {
    int dimension() const override { return 2; }
    double evaluate(const Eigen::VectorXd&, Eigen::VectorXd& g) override {
      g[0] = 1;
      return 1;
    }
  } forgetful;
  EvaluationTracker t2(forgetful, cube(2, 0, 1), OptimizerOptions());
  EXPECT_EQ(eval(t2, {0.1, 0.1}, &value, &g), Outcome::infeasible);
  EXPECT_FALSE(t2.has_feasible());
}

TEST(EvaluationTracker, RefusesCallsOnceTheBudgetIsSpent) {
  Fixture fx;
  OptimizerOptions options;
  options.max_evaluations = 2;
  EvaluationTracker t(fx.f, fx.bounds, options);
  double value = 0;
  Eigen::Vector2d g;
  EXPECT_EQ(eval(t, {0.1, 0.1}, &value, &g), Outcome::feasible);
  EXPECT_FALSE(t.stop_requested());
  EXPECT_EQ(eval(t, {0.2, 0.1}, &value, &g), Outcome::feasible);
  EXPECT_EQ(t.stop_reason(), StopReason::max_evaluations);
  EXPECT_EQ(eval(t, {0.3, 0.1}, &value, &g), Outcome::refused);
  EXPECT_EQ(fx.f.calls, 2);
  EXPECT_EQ(t.stop_status(), Status::max_evaluations);
  EXPECT_THAT(t.stop_message(), HasSubstr("max_evaluations 2"));
}

TEST(EvaluationTracker, ABudgetStopOverridesTheSolversVerdictOnlyIfItShapedIt) {
  Fixture fx;
  OptimizerOptions options;
  options.max_evaluations = 1;
  EvaluationTracker t(fx.f, fx.bounds, options);
  double value = 0;
  Eigen::Vector2d g;
  eval(t, {0.1, 0.1}, &value, &g);
  // The solver stopped by itself at the budget: its verdict stands, unless it says "forced".
  EXPECT_EQ(t.overriding_status(false), std::nullopt);
  EXPECT_EQ(t.overriding_status(true), Status::max_evaluations);
  // After a refusal the solver's verdict is an artefact of the refusals.
  EXPECT_EQ(eval(t, {0.2, 0.1}, &value, &g), Outcome::refused);
  EXPECT_EQ(t.refusals(), 1);
  EXPECT_EQ(t.overriding_status(false), Status::max_evaluations);
}

TEST(EvaluationTracker, RequestsAStopWhenANewBestPassesTheGradientTest) {
  Fixture fx;
  OptimizerOptions options;
  options.gradient_tolerance = 1e-3;
  EvaluationTracker t(fx.f, fx.bounds, options);
  double value = 0;
  Eigen::Vector2d g;
  eval(t, {0.4, 0.5}, &value, &g);
  EXPECT_FALSE(t.stop_requested());
  eval(t, {0.5, 0.5 + 1e-4}, &value, &g);
  EXPECT_EQ(t.stop_reason(), StopReason::gradient_tolerance);
  EXPECT_EQ(t.stop_status(), Status::converged_gradient_tolerance);
  EXPECT_EQ(t.overriding_status(false), Status::converged_gradient_tolerance);
  EXPECT_EQ(eval(t, {0.5, 0.5}, &value, &g), Outcome::refused);
}

TEST(EvaluationTracker, TheStartEvaluationAnswersTheSolversFirstCallAtTheSamePoint) {
  Fixture fx;
  EvaluationTracker t(fx.f, fx.bounds, OptimizerOptions());
  EXPECT_EQ(t.start(Eigen::Vector2d(0.0, 0.0)), std::nullopt);
  double value = 0;
  Eigen::Vector2d g;
  EXPECT_EQ(eval(t, {0.0, 0.0}, &value, &g), Outcome::feasible);
  EXPECT_DOUBLE_EQ(value, 0.5);
  EXPECT_EQ(g, Eigen::Vector2d(-1, -1));
  EXPECT_EQ(fx.f.calls, 1);
  EXPECT_EQ(eval(t, {0.0, 0.0}, &value, &g), Outcome::feasible);  // the cache is used once
  EXPECT_EQ(fx.f.calls, 2);
  EXPECT_EQ(t.evaluations(), 2);
  EXPECT_DOUBLE_EQ(t.summary(Eigen::Vector2d::Zero()).initial_value, 0.5);
}

TEST(EvaluationTracker, StartReportsAnInfeasibleStartAndAStationaryStart) {
  Fixture fx;
  EvaluationTracker infeasible(fx.f, fx.bounds, OptimizerOptions());
  EXPECT_EQ(infeasible.start(Eigen::Vector2d(0.95, 0.5)), Status::infeasible_start);
  EvaluationTracker stationary(fx.f, fx.bounds, OptimizerOptions());
  EXPECT_EQ(stationary.start(Eigen::Vector2d(0.5, 0.5)), Status::converged_gradient_tolerance);
}

TEST(EvaluationTracker, AnExceptionFromTheObjectiveIsKeptAndRethrown) {
  Quadratic q(Eigen::Vector2d(0.5, 0.5));
  testing::ThrowsAt throws(q, 2);
  EvaluationTracker t(throws, cube(2, 0, 1), OptimizerOptions());
  double value = 0;
  Eigen::Vector2d g;
  EXPECT_EQ(eval(t, {0.1, 0.1}, &value, &g), Outcome::feasible);
  EXPECT_EQ(eval(t, {0.2, 0.1}, &value, &g), Outcome::refused);
  EXPECT_EQ(t.stop_reason(), StopReason::exception);
  EXPECT_EQ(eval(t, {0.3, 0.1}, &value, &g), Outcome::refused);
  EXPECT_EQ(throws.calls, 2);
  EXPECT_THROW(t.rethrow_if_failed(), std::runtime_error);
}

TEST(EvaluationTracker, AnObjectiveThatResizesTheGradientIsAnError) {
  struct Resizing final : Objective {
    int dimension() const override { return 2; }
    double evaluate(const Eigen::VectorXd&, Eigen::VectorXd& g) override {
      g = Eigen::VectorXd::Zero(3);
      return 0;
    }
  } resizing;
  EvaluationTracker t(resizing, cube(2, 0, 1), OptimizerOptions());
  try {
    t.start(Eigen::Vector2d(0.5, 0.5));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("resized the gradient from 2 to 3"));
  }
}

}  // namespace
}  // namespace ilosa::hyperopt
