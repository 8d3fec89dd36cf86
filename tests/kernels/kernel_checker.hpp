#pragma once
// Reusable checks of the Kernel contract, so that every kernel gets them for free:
// symmetric positive semi-definite gram, cross() consistent with gram(), cross_point()
// consistent with cross(), and θ- and input-gradients equal to central finite differences.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "kernels/kernel.hpp"
#include "test_support/matrix_compare.hpp"

namespace ilosa::testing {

/// Central-difference step in log θ and in x, and the tolerance the analytic gradients must meet:
/// |analytic − numeric| ≤ kGradientTolerance·(1 + |analytic|). Truncation error is O(h²) ≈ 1e-12
/// and round-off ≈ 1e-16/h ≈ 1e-10, so 1e-6 leaves a wide margin while catching any wrong term.
inline constexpr double kFiniteDifferenceStep = 1e-6;
inline constexpr double kGradientTolerance = 1e-6;
/// Two evaluation paths of the same value (bulk and single-point) may round differently, e.g.
/// where the compiler fuses multiply-adds in one and not the other: 1e-13 relative.
inline constexpr double kConsistencyTolerance = 1e-13;

inline Eigen::MatrixXd random_inputs(int n, int d, std::mt19937_64& rng, double half_width = 1) {
  std::uniform_real_distribution<double> uniform(-half_width, half_width);
  Eigen::MatrixXd X(n, d);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) X(i, j) = uniform(rng);
  return X;
}

/// Sets log θ uniformly at random inside the kernel's log bounds.
inline void randomise_hyperparameters(kernels::Kernel& kernel, std::mt19937_64& rng) {
  const Eigen::VectorXd lo = kernel.log_lower_bounds(), hi = kernel.log_upper_bounds();
  Eigen::VectorXd theta(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    theta(i) = std::uniform_real_distribution<double>(lo(i), hi(i))(rng);
  }
  kernel.set_log_hyperparameters(theta);
}

inline void check_gram_is_symmetric_psd(const kernels::Kernel& kernel, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd K;
  kernel.gram(X, K);
  EXPECT_TRUE(MatricesNear(K, K.transpose(), 1e-14)) << kernel.to_string();
  const double min_eigenvalue = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues()(0);
  EXPECT_GE(min_eigenvalue, -1e-10 * std::max(1.0, K.diagonal().maxCoeff())) << kernel.to_string();
}

inline void check_cross_agrees_with_gram(const kernels::Kernel& kernel, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd K, C;
  kernel.gram(X, K);
  kernel.cross(X, X, C);
  // Off the diagonal the two agree; on it, the gram has the noise of the sample itself.
  Eigen::MatrixXd K_off = K, C_off = C;
  K_off.diagonal().setZero();
  C_off.diagonal().setZero();
  EXPECT_TRUE(MatricesNear(K_off, C_off, 1e-14, kConsistencyTolerance)) << kernel.to_string();
  EXPECT_NEAR(K(0, 0) - C(0, 0), kernel.noise_variance(), 1e-12) << kernel.to_string();
  EXPECT_NEAR(C(0, 0), kernel.prior_variance(), 1e-12) << kernel.to_string();
  EXPECT_TRUE(MatricesNear(kernel.gram_diagonal(X), K.diagonal(), 1e-14, kConsistencyTolerance))
      << kernel.to_string();
  EXPECT_NEAR(kernel.value(X.row(0).transpose(), X.row(1).transpose()), K(0, 1),
              1e-15 + kConsistencyTolerance * std::abs(K(0, 1)))
      << kernel.to_string();
}

inline void check_cross_point_agrees_with_cross(const kernels::Kernel& kernel,
                                                const Eigen::MatrixXd& X,
                                                const Eigen::VectorXd& x) {
  Eigen::MatrixXd C;
  kernel.cross(x.transpose(), X, C);
  Eigen::VectorXd k(X.rows());
  kernel.cross_point(x, X, k, nullptr);
  EXPECT_TRUE(MatricesNear(k, C.transpose(), 1e-14, kConsistencyTolerance)) << kernel.to_string();
  Eigen::MatrixXd G(X.rows(), X.cols());
  Eigen::Ref<Eigen::MatrixXd> G_ref(G);
  Eigen::VectorXd k2(X.rows());
  kernel.cross_point(x, X, k2, &G_ref);
  EXPECT_TRUE(MatricesNear(k2, C.transpose(), 1e-14, kConsistencyTolerance)) << kernel.to_string();
}

inline void check_hyperparameter_gradients(kernels::Kernel& kernel, const Eigen::MatrixXd& X) {
  std::vector<Eigen::MatrixXd> dK;
  kernel.gram_gradients(X, dK);
  ASSERT_EQ(static_cast<int>(dK.size()), kernel.num_hyperparameters()) << kernel.to_string();
  const Eigen::VectorXd theta = kernel.log_hyperparameters();
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    Eigen::VectorXd plus = theta, minus = theta;
    plus(i) += kFiniteDifferenceStep;
    minus(i) -= kFiniteDifferenceStep;
    Eigen::MatrixXd K_plus, K_minus;
    kernel.set_log_hyperparameters(plus);
    kernel.gram(X, K_plus);
    kernel.set_log_hyperparameters(minus);
    kernel.gram(X, K_minus);
    kernel.set_log_hyperparameters(theta);
    const Eigen::MatrixXd numeric = (K_plus - K_minus) / (2 * kFiniteDifferenceStep);
    EXPECT_TRUE(MatricesNear(dK[static_cast<std::size_t>(i)], numeric, kGradientTolerance,
                             kGradientTolerance))
        << kernel.to_string() << " parameter "
        << kernel.hyperparameters()[static_cast<std::size_t>(i)].name;
  }
}

inline void check_contraction_matches_gradients(const kernels::Kernel& kernel,
                                                const Eigen::MatrixXd& X) {
  std::vector<Eigen::MatrixXd> dK;
  kernel.gram_gradients(X, dK);
  Eigen::MatrixXd W = Eigen::MatrixXd::Random(X.rows(), X.rows());
  W = (W + W.transpose()).eval();
  Eigen::VectorXd expected(kernel.num_hyperparameters()), contracted(kernel.num_hyperparameters());
  for (std::size_t i = 0; i < dK.size(); ++i) {
    expected(static_cast<Eigen::Index>(i)) = (W.array() * dK[i].array()).sum();
  }
  kernel.contract_gram_gradients(X, W, contracted);
  EXPECT_TRUE(MatricesNear(contracted, expected, 1e-12, 1e-10)) << kernel.to_string();
}

/// contract_cross_gradients(A, B, W) against central differences of Σ W ∘ cross(A, B) in each
/// log θ (tolerance kGradientTolerance·(1 + |analytic|)). B's first row repeats A's first row:
/// two distinct samples at one place, so white noise must not enter.
inline void check_cross_contraction(kernels::Kernel& kernel, const Eigen::MatrixXd& A,
                                    std::mt19937_64& rng) {
  Eigen::MatrixXd B = random_inputs(7, static_cast<int>(A.cols()), rng);
  B.row(0) = A.row(0);
  Eigen::MatrixXd W(A.rows(), B.rows());
  std::normal_distribution<double> normal;
  for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = normal(rng);
  const int p = kernel.num_hyperparameters();
  Eigen::VectorXd analytic(p);
  kernel.contract_cross_gradients(A, B, W, analytic);
  const Eigen::VectorXd theta = kernel.log_hyperparameters();
  for (int i = 0; i < p; ++i) {
    Eigen::VectorXd plus = theta, minus = theta;
    plus(i) += kFiniteDifferenceStep;
    minus(i) -= kFiniteDifferenceStep;
    Eigen::MatrixXd K_plus, K_minus;
    kernel.set_log_hyperparameters(plus);
    kernel.cross(A, B, K_plus);
    kernel.set_log_hyperparameters(minus);
    kernel.cross(A, B, K_minus);
    kernel.set_log_hyperparameters(theta);
    const double numeric =
        (W.array() * (K_plus - K_minus).array()).sum() / (2 * kFiniteDifferenceStep);
    EXPECT_NEAR(analytic(i), numeric, kGradientTolerance * (1 + std::abs(analytic(i))))
        << kernel.to_string() << " parameter "
        << kernel.hyperparameters()[static_cast<std::size_t>(i)].name;
  }
  // A block of a larger matrix (outer stride ≠ rows) gives the same contraction.
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(W.rows() + 3, W.cols() + 2);
  big.topLeftCorner(W.rows(), W.cols()) = W;
  Eigen::VectorXd from_block(p);
  kernel.contract_cross_gradients(A, B, big.topLeftCorner(W.rows(), W.cols()), from_block);
  EXPECT_TRUE(MatricesNear(from_block, analytic, 1e-14, 1e-12)) << kernel.to_string();
}

inline void check_input_gradient(const kernels::Kernel& kernel, const Eigen::MatrixXd& X,
                                 const Eigen::VectorXd& x) {
  Eigen::MatrixXd G(X.rows(), X.cols());
  Eigen::Ref<Eigen::MatrixXd> G_ref(G);
  Eigen::VectorXd k(X.rows()), k_plus(X.rows()), k_minus(X.rows());
  kernel.cross_point(x, X, k, &G_ref);
  for (Eigen::Index d = 0; d < x.size(); ++d) {
    Eigen::VectorXd xp = x, xm = x;
    xp(d) += kFiniteDifferenceStep;
    xm(d) -= kFiniteDifferenceStep;
    kernel.cross_point(xp, X, k_plus, nullptr);
    kernel.cross_point(xm, X, k_minus, nullptr);
    const Eigen::VectorXd numeric = (k_plus - k_minus) / (2 * kFiniteDifferenceStep);
    EXPECT_TRUE(MatricesNear(G.col(d), numeric, kGradientTolerance, kGradientTolerance))
        << kernel.to_string() << " input dimension " << d;
  }
}

/// All of the above, at `trials` random hyper-parameter settings across the bounds.
inline void check_kernel_contract(kernels::Kernel& kernel, int dimension, std::uint64_t seed,
                                  int trials = 5) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", kernel " + kernel.to_string());
  std::mt19937_64 rng(seed);
  kernel.bind_input_dimension(dimension);
  for (int t = 0; t < trials; ++t) {
    randomise_hyperparameters(kernel, rng);
    const Eigen::MatrixXd X = random_inputs(12, dimension, rng);
    const Eigen::VectorXd x = random_inputs(1, dimension, rng).transpose();
    check_gram_is_symmetric_psd(kernel, X);
    check_cross_agrees_with_gram(kernel, X);
    check_cross_point_agrees_with_cross(kernel, X, x);
    check_hyperparameter_gradients(kernel, X);
    check_contraction_matches_gradients(kernel, X);
    // Its own stream, so that the draws of the other checks stay as they were.
    std::mt19937_64 cross_rng(seed + 7919 * static_cast<std::uint64_t>(t + 1));
    check_cross_contraction(kernel, X, cross_rng);
    check_input_gradient(kernel, X, x);
  }
}

}  // namespace ilosa::testing
