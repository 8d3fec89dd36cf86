#include "hyperopt/multistart.hpp"

#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "hyperopt/registry.hpp"
#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

using testing::cube;
using ::testing::HasSubstr;
using testing::Wavy;

std::function<std::unique_ptr<Objective>()> wavy(int n) {
  return [n] { return std::make_unique<Wavy>(n); };
}

void expect_identical(const MultiStartSummary& a, const MultiStartSummary& b) {
  ASSERT_EQ(a.starts.size(), b.starts.size());
  EXPECT_EQ(a.best_start, b.best_start);
  EXPECT_EQ(a.total_evaluations, b.total_evaluations);
  for (size_t i = 0; i < a.starts.size(); ++i) {
    EXPECT_EQ(a.starts[i].x, b.starts[i].x) << "start " << i;
    EXPECT_EQ(a.starts[i].value, b.starts[i].value) << "start " << i;
    EXPECT_EQ(a.starts[i].evaluations, b.starts[i].evaluations) << "start " << i;
    EXPECT_EQ(a.starts[i].status, b.starts[i].status) << "start " << i;
  }
  EXPECT_EQ(a.best.x, b.best.x);
  EXPECT_EQ(a.best.value, b.best.value);
}

TEST(MultiStartOptions, DefaultsAreValidAndErrorsNameTheField) {
  EXPECT_NO_THROW(MultiStartOptions().validate());
  MultiStartOptions o;
  o.restarts = -1;
  EXPECT_THAT([&] { o.validate(); }, ::testing::ThrowsMessage<InvalidInput>(HasSubstr(
                                         "MultiStartOptions.restarts must be >= 0, got -1")));
  o = MultiStartOptions();
  o.threads = 0;
  EXPECT_THAT([&] { o.validate(); }, ::testing::ThrowsMessage<InvalidInput>(HasSubstr(
                                         "MultiStartOptions.threads must be in [1, 256], got 0")));
}

TEST(MultiStartPoints, AreX0ThenUniformDrawsInsideTheBoxFixedByTheSeed) {
  const Bounds bounds{Eigen::Vector3d(-1, 0, 5), Eigen::Vector3d(1, 1e-3, 6)};
  const Eigen::Vector3d x0(0.5, 5e-4, 5.5);
  const Eigen::MatrixXd p = multistart_points(bounds, x0, 50, 42);
  ASSERT_EQ(p.cols(), 51);
  EXPECT_EQ(p.col(0), x0);
  for (int j = 1; j < p.cols(); ++j) EXPECT_TRUE(bounds.contains(p.col(j))) << "start " << j;
  EXPECT_EQ(p, multistart_points(bounds, x0, 50, 42));
  EXPECT_NE(p.rightCols(50), multistart_points(bounds, x0, 50, 43).rightCols(50));
  // Start j does not depend on how many starts follow it.
  EXPECT_EQ(multistart_points(bounds, x0, 5, 42), p.leftCols(6));
  // Roughly uniform: the sample mean of 5000 draws of the first coordinate is near 0.
  const Eigen::MatrixXd many = multistart_points(bounds, x0, 5000, 1);
  EXPECT_NEAR(many.row(0).rightCols(5000).mean(), 0.0, 0.05);
}

TEST(MultiStart, FindsTheGlobalMinimumThatTheStartX0Misses) {
  // x0 = 3 sits in the basin of the local minimum near π; the global one is at 0 (value −1).
  for (const auto& name : optimizer_names()) {
    const auto optimizer = make_optimizer(name);
    MultiStartOptions options;
    options.restarts = 10;
    options.seed = 3;
    const auto m = minimize_multistart(wavy(1), *optimizer, cube(1, -8, 8),
                                       Eigen::VectorXd::Constant(1, 3.0), options);
    ASSERT_EQ(m.starts.size(), 11u);
    EXPECT_GT(m.starts[0].value, -0.6) << name << ": x0 alone stays in the local basin";
    ASSERT_TRUE(m.best.usable()) << m.best.brief_report();
    EXPECT_NE(m.best_start, 0);
    EXPECT_NEAR(m.best.value, -1.0, 1e-10) << name;
    EXPECT_NEAR(m.best.x[0], 0.0, 1e-5) << name;
    int total = 0;
    for (const auto& s : m.starts) total += s.evaluations;
    EXPECT_EQ(m.total_evaluations, total);
  }
}

TEST(MultiStart, SameSeedSameResultBitForBitAndTheThreadCountDoesNotMatter) {
  for (const auto& name : optimizer_names()) {
    const auto optimizer = make_optimizer(name);
    const Bounds bounds = cube(3, -6, 6);
    const Eigen::Vector3d x0(2.5, -3.0, 4.0);
    MultiStartOptions options;
    options.restarts = 12;
    options.seed = 2021;
    const auto one = minimize_multistart(wavy(3), *optimizer, bounds, x0, options);
    const auto again = minimize_multistart(wavy(3), *optimizer, bounds, x0, options);
    SCOPED_TRACE(name);
    expect_identical(one, again);
    for (const int threads : {2, 3, 16}) {
      options.threads = threads;
      SCOPED_TRACE(threads);
      expect_identical(one, minimize_multistart(wavy(3), *optimizer, bounds, x0, options));
    }
    options.seed = 2022;
    const auto other = minimize_multistart(wavy(3), *optimizer, bounds, x0, options);
    EXPECT_NE(one.starts[1].x, other.starts[1].x);
  }
}

TEST(MultiStart, EachStartGetsItsOwnObjective) {
  std::atomic<int> made{0};
  const auto optimizer = make_optimizer("nlopt-lbfgs");
  MultiStartOptions options;
  options.restarts = 6;
  options.threads = 2;
  minimize_multistart(
      [&] {
        ++made;
        return std::make_unique<Wavy>(2);
      },
      *optimizer, cube(2, -3, 3), Eigen::Vector2d(1, 1), options);
  EXPECT_EQ(made.load(), 7);
}

TEST(MultiStart, TiesGoToTheEarliestStart) {
  // A constant objective: every start stops at once with the same value.
  struct Flat final : Objective {
    int dimension() const override { return 2; }
    double evaluate(const Eigen::VectorXd&, Eigen::VectorXd& g) override {
      g.setZero();
      return 1.0;
    }
  };
  const auto optimizer = make_optimizer("ceres-lbfgs");
  MultiStartOptions options;
  options.restarts = 5;
  options.threads = 3;
  const auto m = minimize_multistart([] { return std::make_unique<Flat>(); }, *optimizer,
                                     cube(2, -1, 1), Eigen::Vector2d(0.25, 0.5), options);
  EXPECT_EQ(m.best_start, 0);
  EXPECT_EQ(m.best.x, m.starts[0].x);
  EXPECT_TRUE(m.best.x.isApprox(Eigen::Vector2d(0.25, 0.5), 1e-15));
}

TEST(MultiStart, UsableStartsBeatUnusableOnesAndAllUnusableIsReported) {
  // Infeasible where x < 0: x0 = −1 cannot start, the random starts in [0, 8] can.
  struct HalfInfeasible final : Objective {
    int dimension() const override { return 1; }
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
      if (x[0] < 0) return testing::kInf;
      g[0] = 2 * (x[0] - 1);
      return (x[0] - 1) * (x[0] - 1);
    }
  };
  const auto factory = [] { return std::make_unique<HalfInfeasible>(); };
  const auto optimizer = make_optimizer("nlopt-lbfgs");
  MultiStartOptions options;
  options.restarts = 4;
  const auto m = minimize_multistart(
      factory, *optimizer,
      Bounds{Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 8.0)},
      Eigen::VectorXd::Constant(1, -1.0), options);
  EXPECT_EQ(m.starts[0].status, Status::infeasible_start);
  ASSERT_TRUE(m.best.usable()) << m.best.brief_report();
  EXPECT_NE(m.best_start, 0);
  EXPECT_NEAR(m.best.x[0], 1.0, 1e-6);

  options.restarts = 0;
  const auto none = minimize_multistart(
      factory, *optimizer,
      Bounds{Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 8.0)},
      Eigen::VectorXd::Constant(1, -1.0), options);
  EXPECT_FALSE(none.best.usable());
  EXPECT_EQ(none.best_start, 0);
  EXPECT_EQ(none.best.status, Status::infeasible_start);
}

TEST(MultiStart, RethrowsTheLowestIndexStartsExceptionWhateverTheThreadCount) {
  // Every start whose first point has x > 0 throws, naming that point.
  struct ThrowsRight final : Objective {
    int dimension() const override { return 1; }
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
      if (first_ && x[0] > 0) {
        std::ostringstream out;
        out.precision(17);
        out << "start at " << x[0];
        throw std::runtime_error(out.str());
      }
      first_ = false;
      g[0] = 2 * x[0];
      return x[0] * x[0];
    }
    bool first_ = true;
  };
  const auto optimizer = make_optimizer("nlopt-lbfgs");
  const Bounds bounds = cube(1, -1, 1);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, -0.5);
  MultiStartOptions options;
  options.restarts = 30;
  options.seed = 5;
  const Eigen::MatrixXd points = multistart_points(bounds, x0, options.restarts, options.seed);
  int first_bad = 0;
  while (points(0, first_bad) <= 0) ++first_bad;
  std::ostringstream expected;
  expected.precision(17);
  expected << "start at " << points(0, first_bad);
  for (const int threads : {1, 2, 4}) {
    options.threads = threads;
    try {
      minimize_multistart([] { return std::make_unique<ThrowsRight>(); }, *optimizer, bounds, x0,
                          options);
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(e.what(), expected.str()) << threads << " threads";
    }
  }
}

TEST(MultiStart, AFactoryReturningNullIsAnError) {
  const auto optimizer = make_optimizer("nlopt-lbfgs");
  EXPECT_THAT(
      [&] {
        minimize_multistart([] { return std::unique_ptr<Objective>(); }, *optimizer, cube(1, -1, 1),
                            Eigen::VectorXd::Zero(1), MultiStartOptions());
      },
      ::testing::ThrowsMessage<InvalidInput>(
          HasSubstr("make_objective returned null for start 0")));
}

}  // namespace
}  // namespace ilosa::hyperopt
