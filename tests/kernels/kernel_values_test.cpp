// Kernel values on hand-computed cases, and the white-noise-by-index rule.
#include <cmath>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "kernels/kernel_registry.hpp"

namespace ilosa::kernels {
namespace {

double value_at(const std::string& spec, const Eigen::RowVectorXd& a, const Eigen::RowVectorXd& b) {
  auto kernel = make_kernel(spec);
  kernel->bind_input_dimension(static_cast<int>(a.size()));
  Eigen::MatrixXd K;
  kernel->cross(a, b, K);
  return K(0, 0);
}

TEST(KernelValues, RbfUsesTheGpmlLengthScaleConvention) {
  // exp(−r²/(2ℓ²)) with r = 1, ℓ = 2: exp(−1/8).
  EXPECT_NEAR(value_at("rbf(length_scale=2)", Eigen::RowVector2d(0, 0), Eigen::RowVector2d(1, 0)),
              std::exp(-1.0 / 8.0), 1e-15);
  // ARD: r² = (1/2)² + (3/1)².
  EXPECT_NEAR(
      value_at("rbf(ard,length_scale=[2,1])", Eigen::RowVector2d(0, 0), Eigen::RowVector2d(1, 3)),
      std::exp(-0.5 * (0.25 + 9.0)), 1e-15);
}

TEST(KernelValues, MaternAndRqMatchTheirFormulas) {
  const double r = 0.7;
  const Eigen::RowVectorXd a = Eigen::RowVectorXd::Zero(1), b = Eigen::RowVectorXd::Constant(1, r);
  EXPECT_NEAR(value_at("matern32", a, b), (1 + std::sqrt(3.0) * r) * std::exp(-std::sqrt(3.0) * r),
              1e-15);
  EXPECT_NEAR(value_at("matern52", a, b),
              (1 + std::sqrt(5.0) * r + 5.0 * r * r / 3.0) * std::exp(-std::sqrt(5.0) * r), 1e-15);
  EXPECT_NEAR(value_at("rq(alpha=2)", a, b), std::pow(1 + r * r / 4.0, -2.0), 1e-15);
}

TEST(KernelValues, WendlandHasCompactSupport) {
  // D = 2: e = 4, k = (1 − r)⁴ (4r + 1).
  EXPECT_NEAR(
      value_at("wendland(length_scale=2)", Eigen::RowVector2d(0, 0), Eigen::RowVector2d(1, 0)),
      std::pow(0.5, 4) * 3.0, 1e-15);
  EXPECT_EQ(
      value_at("wendland(length_scale=2)", Eigen::RowVector2d(0, 0), Eigen::RowVector2d(2.5, 0)),
      0.0);
}

TEST(KernelValues, WhiteNoiseIsAddedBySampleIndexNotByInputValue) {
  auto kernel = make_kernel("const(value=2)*rbf+white(noise=0.5)");
  kernel->bind_input_dimension(1);
  Eigen::MatrixXd X(3, 1);
  X << 0.0, 0.0, 1.0;  // samples 0 and 1 sit at the same place
  Eigen::MatrixXd K;
  kernel->gram(X, K);
  EXPECT_DOUBLE_EQ(K(0, 0), 2.5);
  EXPECT_DOUBLE_EQ(K(0, 1), 2.0);  // same input, different samples: no noise
  EXPECT_DOUBLE_EQ(K(1, 1), 2.5);
  Eigen::MatrixXd C;
  kernel->cross(X, X, C);
  EXPECT_DOUBLE_EQ(C(0, 0), 2.0);  // cross() never adds noise
  EXPECT_DOUBLE_EQ(kernel->prior_variance(), 2.0);
  EXPECT_DOUBLE_EQ(kernel->noise_variance(), 0.5);
}

TEST(KernelValues, NoiseOfAProductIsScaled) {
  auto kernel = make_kernel("const(value=3)*white(noise=0.5)");
  EXPECT_DOUBLE_EQ(kernel->prior_variance(), 0.0);
  EXPECT_DOUBLE_EQ(kernel->noise_variance(), 1.5);
}

TEST(KernelValues, ArdBroadcastsOneLengthScaleAndRejectsAWrongCount) {
  auto kernel = make_kernel("rbf(ard,length_scale=0.3)");
  kernel->bind_input_dimension(3);
  EXPECT_EQ(kernel->num_hyperparameters(), 3);
  auto fixed = make_kernel("rbf(ard,length_scale=[0.3,0.4])");
  EXPECT_THROW(fixed->bind_input_dimension(3), InvalidInput);
}

}  // namespace
}  // namespace ilosa::kernels
