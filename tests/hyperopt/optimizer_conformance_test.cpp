// Checks every registered backend must pass: standard test functions to stated tolerances,
// infeasible regions and starts, budgets, exceptions, determinism and input errors.
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "extending/restarting_optimizer.hpp"
#include "hyperopt/registry.hpp"
#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

using testing::cube;
using ::testing::HasSubstr;
using testing::kInf;
using testing::Quadratic;
using testing::Rosenbrock;
using testing::WithInfeasibleRegion;

// A user's own optimiser, the worked example of docs/extending.md, registered from outside the
// library before the suite lists the names (static initialisation in the order written): the
// suite runs on it as on the library's backends.
[[maybe_unused]] const bool kUserOptimizerRegistered = [] {
  user_optimizers::register_restarting_optimizer();
  return true;
}();

class OptimizerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Optimizer> make(const OptimizerOptions& options = {}) const {
    return make_optimizer(GetParam(), options);
  }
};

void expect_consistent(Objective& f, const Bounds& bounds, const OptimizationSummary& s) {
  ASSERT_TRUE(bounds.contains(s.x)) << s.brief_report();
  Eigen::VectorXd g(f.dimension());
  EXPECT_EQ(f.evaluate(s.x, g), s.value) << "the value is f(x) at the returned x";
  if (std::isfinite(s.value)) {
    EXPECT_EQ(g, s.gradient);
  }
}

TEST_P(OptimizerConformance, NameAndOptionsAreThoseAskedFor) {
  OptimizerOptions options;
  options.lbfgs_memory = 7;
  const auto optimizer = make(options);
  EXPECT_EQ(optimizer->name(), GetParam());
  EXPECT_EQ(optimizer->options().lbfgs_memory, 7);
}

TEST_P(OptimizerConformance, MinimisesRosenbrockInTwoAndFiveDimensions) {
  for (const int n : {2, 5}) {
    Rosenbrock f(n);
    const Bounds bounds = cube(n, -5, 5);
    Eigen::VectorXd x0 = Eigen::VectorXd::Constant(n, 1.0);
    for (int i = 0; i < n; i += 2) x0[i] = -1.2;
    const auto s = make()->minimize(f, bounds, x0);
    ASSERT_TRUE(s.usable()) << s.brief_report();
    EXPECT_TRUE(is_converged(s.status) || s.status == Status::roundoff_limited) << s.brief_report();
    EXPECT_LT((s.x - Eigen::VectorXd::Ones(n)).lpNorm<Eigen::Infinity>(), 1e-5)
        << "n = " << n << ": " << s.brief_report();
    EXPECT_LT(s.value, 1e-10) << s.brief_report();
    EXPECT_LT(s.evaluations, 300) << s.brief_report();
    EXPECT_GT(s.initial_value, s.value);
    expect_consistent(f, bounds, s);
  }
}

// Centre (2, −0.5, −3, 0.25) with box [−1, 1]⁴ and weights (1, 10, 1, 0.1): the optimum is
// (1, −0.5, −1, 0.25) with value 5, two coordinates on their bounds, one weakly weighted.
Quadratic bounded_quadratic() {
  return Quadratic((Eigen::Vector4d() << 2, -0.5, -3, 0.25).finished(),
                   (Eigen::Vector4d() << 1, 10, 1, 0.1).finished());
}
const Eigen::Vector4d kBoundedOptimum(1, -0.5, -1, 0.25);
const Eigen::Vector4d kBoundedStart(0.3, 0.9, 0.4, -0.6);

TEST_P(OptimizerConformance, FindsABoundedQuadraticsOptimumOnTheBounds) {
  // With the default options: the value to 1e-9, the active coordinates to 1e-6 of their
  // bounds; the weak coordinate only as well as relative_function_tolerance = 1e-10 of f = 5
  // implies (|Δx| ~ sqrt(5e-10 / 0.1) ~ 7e-5).
  Quadratic f = bounded_quadratic();
  const Bounds bounds = cube(4, -1, 1);
  const auto s = make()->minimize(f, bounds, kBoundedStart);
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_NEAR(s.value, 5.0, 1e-9) << s.brief_report();
  EXPECT_NEAR(s.x[0], 1.0, 1e-6) << s.brief_report();
  EXPECT_NEAR(s.x[2], -1.0, 1e-6) << s.brief_report();
  EXPECT_LT((s.x - kBoundedOptimum).lpNorm<Eigen::Infinity>(), 2e-4) << s.brief_report();
  expect_consistent(f, bounds, s);
}

TEST_P(OptimizerConformance, FindsTheBoundedOptimumToTheGradientTestWhenFunctionTestIsOff) {
  // Only the gradient test (1e-8) and the parameter test stop the run: every coordinate then
  // ends within |g| / (2 w) = 5e-8 of the optimum.
  Quadratic f = bounded_quadratic();
  const Bounds bounds = cube(4, -1, 1);
  OptimizerOptions options;
  options.relative_function_tolerance = 0;
  const auto s = make(options)->minimize(f, bounds, kBoundedStart);
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_LT((s.x - kBoundedOptimum).lpNorm<Eigen::Infinity>(), 1e-6) << s.brief_report();
  EXPECT_LT(s.projected_gradient_norm, 1e-7) << s.brief_report();
  EXPECT_NEAR(s.value, 5.0, 1e-10) << s.brief_report();
}

TEST_P(OptimizerConformance, RecoversFromInfeasibleTrialSteps) {
  // Rosenbrock's first gradient step from (−1.2, 1) overshoots far; beyond |x|∞ = 2.5 the
  // objective is +inf, so those trial points must be rejected and the run still converge.
  Rosenbrock inner(2);
  WithInfeasibleRegion f(
      inner, [](const Eigen::VectorXd& x) { return x.lpNorm<Eigen::Infinity>() > 2.5; });
  const Bounds bounds = cube(2, -10, 10);
  const auto s = make()->minimize(f, bounds, Eigen::Vector2d(-1.2, 1.0));
  EXPECT_GT(s.infeasible_evaluations, 0) << "the test must exercise infeasible points";
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_LT((s.x - Eigen::Vector2d::Ones()).lpNorm<Eigen::Infinity>(), 1e-5) << s.brief_report();
  expect_consistent(f, bounds, s);
}

TEST_P(OptimizerConformance, StaysOnTheFeasibleSideOfAnInfeasibleRegion) {
  // The unconstrained optimum (2, 0) lies where f is +inf (x0 > 1), like a likelihood whose
  // Cholesky fails past some length scale. The wall is a constraint the solver cannot see, so
  // it may stall along it (the constrained minimum is 1 at (1, 0)); the result must be
  // feasible, usable and far below the start value 17.
  Quadratic inner(Eigen::Vector2d(2.0, 0.0));
  WithInfeasibleRegion f(inner, [](const Eigen::VectorXd& x) { return x[0] > 1.0; });
  const Bounds bounds = cube(2, -3, 3);
  const auto s = make()->minimize(f, bounds, Eigen::Vector2d(-2.0, 1.0));
  EXPECT_GT(s.infeasible_evaluations, 0);
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_LE(s.x[0], 1.0);
  EXPECT_GT(s.x[0], 0.99) << s.brief_report();
  EXPECT_LT(s.value, 1.1) << s.brief_report();
  EXPECT_LT(s.evaluations, 200) << s.brief_report();
  expect_consistent(f, bounds, s);
}

TEST_P(OptimizerConformance, ReportsAnInfeasibleStartWithoutRunningTheSolver) {
  Rosenbrock inner(2);
  WithInfeasibleRegion f(inner, [](const Eigen::VectorXd& x) { return x[0] < 0; });
  const auto s = make()->minimize(f, cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
  EXPECT_EQ(s.status, Status::infeasible_start) << s.brief_report();
  EXPECT_FALSE(s.usable());
  EXPECT_EQ(s.evaluations, 1);
  EXPECT_EQ(s.value, kInf);
  EXPECT_EQ(s.initial_value, kInf);
  EXPECT_NEAR(s.x[0], -1.2, 1e-12);
}

TEST_P(OptimizerConformance, NanIsTreatedAsInfeasible) {
  Rosenbrock inner(2);
  WithInfeasibleRegion f(
      inner, [](const Eigen::VectorXd& x) { return x.lpNorm<Eigen::Infinity>() > 2.5; },
      std::nan(""));
  const auto s = make()->minimize(f, cube(2, -10, 10), Eigen::Vector2d(-1.2, 1.0));
  EXPECT_GT(s.infeasible_evaluations, 0);
  ASSERT_TRUE(s.usable()) << s.brief_report();
  EXPECT_LT((s.x - Eigen::Vector2d::Ones()).lpNorm<Eigen::Infinity>(), 1e-5) << s.brief_report();
}

TEST_P(OptimizerConformance, StopsWhenTheEvaluationBudgetIsSpent) {
  for (const int budget : {1, 2, 7}) {
    Rosenbrock f(2);
    OptimizerOptions options;
    options.max_evaluations = budget;
    const auto s = make(options)->minimize(f, cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
    EXPECT_EQ(s.status, Status::max_evaluations) << "budget " << budget << ": " << s.brief_report();
    EXPECT_TRUE(s.usable());
    EXPECT_LE(f.calls, budget);
    EXPECT_EQ(s.evaluations, f.calls);
    if (budget == 1) {
      EXPECT_EQ(s.value, s.initial_value);
    } else if (budget == 7) {
      EXPECT_LT(s.value, s.initial_value);
    }
  }
}

TEST_P(OptimizerConformance, StopsWhenTheTimeLimitIsSpent) {
  // Every call takes 2 ms against a limit of 1 ms, so the first check after a call stops it.
  struct Slow final : Objective {
    int dimension() const override { return 2; }
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return rosenbrock.evaluate(x, g);
    }
    Rosenbrock rosenbrock{2};
  } f;
  OptimizerOptions options;
  options.max_seconds = 1e-3;
  const auto s = make(options)->minimize(f, cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
  EXPECT_EQ(s.status, Status::max_time) << s.brief_report();
  EXPECT_TRUE(s.usable());
  EXPECT_LT(s.evaluations, 30) << s.brief_report();
}

TEST_P(OptimizerConformance, AStationaryStartConvergesOnTheGradientTestAtOnce) {
  Quadratic f(Eigen::Vector2d(0.5, -0.5));
  const auto s = make()->minimize(f, cube(2, -1, 1), Eigen::Vector2d(0.5, -0.5));
  EXPECT_EQ(s.status, Status::converged_gradient_tolerance) << s.brief_report();
  EXPECT_EQ(s.evaluations, 1);
  EXPECT_EQ(s.value, 0.0);
}

TEST_P(OptimizerConformance, AnExceptionFromTheObjectivePropagatesUnchanged) {
  Rosenbrock inner(2);
  testing::ThrowsAt f(inner, 4);
  try {
    make()->minimize(f, cube(2, -5, 5), Eigen::Vector2d(-1.2, 1.0));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "objective failed on purpose");
  }
  EXPECT_EQ(f.calls, 4) << "no call after the one that threw";
}

TEST_P(OptimizerConformance, SameInputGivesTheSameResultBitForBit) {
  Rosenbrock f1(3), f2(3);
  const Bounds bounds = cube(3, -4, 4);
  const Eigen::Vector3d x0(-1.5, 2.0, 0.5);
  const auto optimizer = make();
  const auto a = optimizer->minimize(f1, bounds, x0);
  const auto b = optimizer->minimize(f2, bounds, x0);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.status, b.status);
}

TEST_P(OptimizerConformance, BadInputIsAnErrorNamingTheFieldAndValue) {
  Rosenbrock f(2);
  const auto optimizer = make();
  const auto error_of = [&](const Bounds& bounds, const Eigen::VectorXd& x0) -> std::string {
    try {
      optimizer->minimize(f, bounds, x0);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(error_of(cube(2, -1, 1), Eigen::Vector2d(0.5, 1.5)),
              HasSubstr("x0[1] = 1.5 is outside the bounds [-1, 1]"));
  EXPECT_THAT(error_of(cube(3, -1, 1), Eigen::Vector3d::Zero()),
              HasSubstr("objective dimension 2 does not match the bounds' dimension 3"));
  EXPECT_THAT(error_of(cube(2, -1, 1), Eigen::Vector3d::Zero()),
              HasSubstr("x0 has 3 entries but the bounds have 2"));
  EXPECT_THAT(error_of({Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)}, Eigen::Vector2d(1, 0.5)),
              HasSubstr("bounds.lower[0] = 1 must be < bounds.upper[0] = 1"));
  OptimizerOptions bad;
  bad.max_evaluations = -3;
  try {
    make(bad);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("max_evaluations must be >= 1, got -3"));
  }
}

// The example's restart happens where nlopt-lbfgs's line search fails: along a wall of +inf
// across the optimum (nlopt_lbfgs.hpp), and it ends no worse.
TEST(UserOptimizer, RestartsFromTheBestPointAfterAFailedLineSearch) {
  Quadratic inner(Eigen::Vector2d(2.0, 0.0));
  WithInfeasibleRegion f(inner, [](const Eigen::VectorXd& x) { return x[0] > 1.0; });
  const Bounds bounds = cube(2, -3, 3);
  const auto plain = make_optimizer("nlopt-lbfgs")->minimize(f, bounds, Eigen::Vector2d(-2, 1));
  ASSERT_EQ(plain.status, Status::line_search_failed) << plain.brief_report();
  const auto restarted =
      make_optimizer("nlopt-lbfgs-restarted")->minimize(f, bounds, Eigen::Vector2d(-2, 1));
  EXPECT_THAT(restarted.message, HasSubstr("restarted: "));
  EXPECT_GT(restarted.evaluations, plain.evaluations);
  EXPECT_LE(restarted.value, plain.value);
  EXPECT_EQ(restarted.initial_value, plain.initial_value);
  EXPECT_EQ(restarted.optimizer, "nlopt-lbfgs-restarted");
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, OptimizerConformance,
                         ::testing::ValuesIn(optimizer_names()), [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace ilosa::hyperopt
