#include "hyperopt/logistic_box.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "test_objectives.hpp"

namespace ilosa::hyperopt {
namespace {

Bounds test_box() { return {Eigen::Vector3d(-2, 0.5, -7), Eigen::Vector3d(3, 0.75, 4)}; }

TEST(LogisticBox, MapsZeroToTheCentreAndRoundTrips) {
  const Bounds b = test_box();
  const LogisticBox box(b);
  EXPECT_TRUE(box.to_box(Eigen::Vector3d::Zero()).isApprox((b.lower + b.upper) / 2, 1e-15));
  std::mt19937_64 generator(7);
  std::uniform_real_distribution<double> unit(0.001, 0.999);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i) x[i] = b.lower[i] + (b.upper[i] - b.lower[i]) * unit(generator);
    const Eigen::VectorXd back = box.to_box(box.from_box(x));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(back[i], x[i], 1e-14 * (b.upper[i] - b.lower[i])) << "seed 7, trial " << trial;
    }
  }
}

TEST(LogisticBox, DerivativeEqualsCentralDifferencesOfTheMap) {
  const LogisticBox box(test_box());
  // h = 1e-3 balances truncation (h²/6 relative, as every derivative of σ is of the size of
  // σ' out there) against rounding (ε |x| / h absolute).
  const double h = 1e-3;
  for (const double z : {-12.0, -3.0, -0.4, 0.0, 0.7, 5.0, 12.0}) {
    const Eigen::Vector3d z0 = Eigen::Vector3d::Constant(z);
    const Eigen::VectorXd d = box.derivative(z0);
    const Eigen::VectorXd fd =
        (box.to_box(z0.array() + h).matrix() - box.to_box(z0.array() - h).matrix()) / (2 * h);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(d[i], fd[i], 1e-6 * std::abs(d[i]) + 2e-12) << "z = " << z << ", i = " << i;
    }
  }
}

TEST(LogisticBox, ChainRuleGradientOfTheComposedObjectivePassesAFiniteDifferenceTest) {
  // h(z) = f(x(z)) with f Rosenbrock; ∂h/∂z = ∂f/∂x ⊙ dx/dz is what ceres-lbfgs hands Ceres.
  const Bounds b = testing::cube(3, -2, 2);
  const LogisticBox box(b);
  testing::Rosenbrock f(3);
  const auto h = [&](const Eigen::VectorXd& z, Eigen::VectorXd* gz) {
    Eigen::VectorXd gx(3);
    const double value = f.evaluate(box.to_box(z), gx);
    if (gz != nullptr) *gz = gx.cwiseProduct(box.derivative(z));
    return value;
  };
  std::mt19937_64 generator(11);
  std::normal_distribution<double> normal(0.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd z(3);
    for (int i = 0; i < 3; ++i) z[i] = normal(generator);
    Eigen::VectorXd gz;
    h(z, &gz);
    for (int i = 0; i < 3; ++i) {
      const double step = 1e-6;
      Eigen::VectorXd up = z, down = z;
      up[i] += step;
      down[i] -= step;
      const double fd = (h(up, nullptr) - h(down, nullptr)) / (2 * step);
      EXPECT_NEAR(gz[i], fd, 1e-6 * (1 + std::abs(fd)))
          << "seed 11, trial " << trial << ", i " << i;
    }
  }
}

TEST(LogisticBox, StaysInsideTheBoxAndLandsOnTheBoundsForHugeZ) {
  const Bounds b = test_box();
  const LogisticBox box(b);
  const Eigen::VectorXd high = box.to_box(Eigen::Vector3d::Constant(800));
  const Eigen::VectorXd low = box.to_box(Eigen::Vector3d::Constant(-800));
  EXPECT_EQ(high, b.upper);
  EXPECT_EQ(low, b.lower);
  EXPECT_EQ(box.derivative(Eigen::Vector3d::Constant(800)), Eigen::Vector3d::Zero());
  EXPECT_TRUE(b.contains(box.to_box(Eigen::Vector3d(36.5, -36.5, 30))));
}

TEST(LogisticBox, DerivativeKeepsItsRelativeAccuracyNextToTheBounds) {
  // σ(z)(1 − σ(z)) computed as written loses the factor 1 − σ(z) to cancellation for large z.
  const LogisticBox box(testing::cube(1, 0, 2));
  for (const double z : {-30.0, 30.0}) {
    const double e = std::exp(-30.0);
    const double expected = 2 * e / ((1 + e) * (1 + e));
    const double d = box.derivative(Eigen::VectorXd::Constant(1, z))[0];
    EXPECT_NEAR(d / expected, 1.0, 1e-14) << "z = " << z;
  }
}

TEST(LogisticBox, MovesAStartOnABoundInsideByTheMargin) {
  const Bounds b = test_box();
  const LogisticBox box(b);
  const Eigen::VectorXd x = box.to_box(box.from_box(b.upper));
  const Eigen::VectorXd width = b.upper - b.lower;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.upper[i] - x[i], LogisticBox::kStartMargin * width[i], 1e-9 * width[i]);
  }
  EXPECT_TRUE(box.from_box(b.lower).allFinite());
}

}  // namespace
}  // namespace ilosa::hyperopt
