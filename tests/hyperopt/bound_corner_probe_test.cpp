// The bound-corner probe and the shared evaluation cache of the multi-start.
#include <gtest/gtest.h>

#include "hyperopt/bound_corner_probe.hpp"
#include "hyperopt/multistart.hpp"
#include "hyperopt/registry.hpp"
#include "hyperopt/shared_evaluation_cache.hpp"
#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {
using testing::cube;
using testing::Quadratic;

TEST(BoundCornerProbe, FindsAnOptimumOnACornerInTwoEvaluations) {
  for (const std::string& name : optimizer_names()) {
    Quadratic f(Eigen::Vector3d(5, -5, 7));  // beyond the upper, lower, upper bounds
    const auto optimizer = make_optimizer(name);
    const auto summary =
        minimize_with_corner_probe(*optimizer, f, cube(3, -1, 1), Eigen::Vector3d(0.2, 0.3, -0.4));
    EXPECT_EQ(summary.evaluations, 2) << name;
    EXPECT_EQ(f.calls, 2) << name;
    EXPECT_EQ(summary.status, Status::converged_gradient_tolerance) << name;
    EXPECT_EQ(summary.x, Eigen::Vector3d(1, -1, 1)) << name;
  }
}

TEST(BoundCornerProbe, HandsAnInteriorOptimumToTheBackend) {
  for (const std::string& name : optimizer_names()) {
    Quadratic f(Eigen::Vector3d(0.5, 5, -0.25));  // interior in x and z, on a bound in y
    const auto optimizer = make_optimizer(name);
    const auto summary =
        minimize_with_corner_probe(*optimizer, f, cube(3, -1, 1), Eigen::Vector3d(0, 0, 0));
    EXPECT_GT(summary.evaluations, 2) << name;
    EXPECT_EQ(summary.evaluations, f.calls) << name;
    EXPECT_NEAR(summary.x(0), 0.5, 1e-4) << name;
    EXPECT_NEAR(summary.x(1), 1.0, 1e-4) << name;
    EXPECT_NEAR(summary.x(2), -0.25, 1e-4) << name;
  }
}

TEST(BoundCornerProbe, CanBeSwitchedOff) {
  Quadratic f(Eigen::Vector3d(5, -5, 7));
  OptimizerOptions options;
  options.probe_bound_corner = false;
  const auto optimizer = make_optimizer("nlopt-lbfgs", options);
  const auto summary =
      minimize_with_corner_probe(*optimizer, f, cube(3, -1, 1), Eigen::Vector3d(0.2, 0.3, -0.4));
  EXPECT_NE(summary.message.find("NLopt"), std::string::npos) << summary.message;
}

TEST(SharedEvaluationCache, AnswersBitIdenticalPointsOnly) {
  SharedEvaluationCache cache;
  Quadratic inner(Eigen::Vector2d(0, 0));
  auto* counter = &inner;
  struct Forward final : Objective {
    explicit Forward(Quadratic* q) : q_(q) {}
    int dimension() const override { return 2; }
    double evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& g) override {
      return q_->evaluate(x, g);
    }
    Quadratic* q_;
  };
  CachedObjective f(std::make_unique<Forward>(counter), cache);
  Eigen::VectorXd g(2);
  EXPECT_EQ(f.evaluate(Eigen::Vector2d(1, 2), g), 5.0);
  EXPECT_EQ(f.evaluate(Eigen::Vector2d(1, 2), g), 5.0);
  EXPECT_EQ(g, Eigen::Vector2d(2, 4));
  EXPECT_EQ(f.evaluate(Eigen::Vector2d(1, std::nextafter(2.0, 3.0)), g),
            1 + std::pow(std::nextafter(2.0, 3.0), 2));
  EXPECT_EQ(inner.calls, 2);
  EXPECT_EQ(cache.hits(), 1);
}

TEST(SharedEvaluationCache, StartsMeetingAtOneCornerEvaluateItOnce) {
  const auto optimizer = make_optimizer("nlopt-lbfgs");
  MultiStartOptions options;
  options.restarts = 9;
  options.seed = 4;
  int created = 0;
  std::vector<Quadratic*> made;
  const auto summary = minimize_multistart(
      [&] {
        ++created;
        return std::make_unique<Quadratic>(Eigen::Vector2d(3, 3));
      },
      *optimizer, cube(2, -1, 1), Eigen::Vector2d(0, 0), options);
  EXPECT_EQ(created, 10);
  EXPECT_EQ(summary.total_evaluations, 20);  // two per start, as requested by the optimisers
  EXPECT_EQ(summary.cache_hits, 9);          // the corner was evaluated once
  EXPECT_EQ(summary.best.x, Eigen::Vector2d(1, 1));
}

}  // namespace
}  // namespace ilosa::hyperopt
