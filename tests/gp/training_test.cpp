// Hyper-parameter training on both optimiser backends against scikit-learn's trained optima
// (fixtures from make_sklearn_fixtures.py: ILoSA's reference kernel and bounds, L-BFGS-B with
// 20 restarts), determinism across seeds and threads, and failed factorisations.
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "gp/training.hpp"
#include "kernels/kernel_registry.hpp"
#include "sklearn_fixtures.hpp"

namespace ilosa::gp {
namespace {

TrainingOptions options_for(const std::string& optimizer, int threads = 1) {
  TrainingOptions options;
  options.optimizer = optimizer;
  options.restarts = 20;
  options.seed = 1;
  options.threads = threads;
  return options;
}

TEST(Training, BothBackendsReachScikitLearnsOptimumOnTheFixtures) {
  const auto fixtures = ilosa::testing::load_sklearn_fixtures();
  ASSERT_EQ(fixtures.at("trained").size(), 3u);
  for (const auto& c : fixtures.at("trained")) {
    const std::string name = c.at("name").get<std::string>();
    const Eigen::MatrixXd X = ilosa::testing::to_matrix(c.at("X"));
    const Eigen::MatrixXd Y = ilosa::testing::to_matrix(c.at("Y"));
    const double sklearn_lml = c.at("lml").get<double>();
    auto kernel = kernels::make_kernel(c.at("kernel_spec").get<std::string>());
    double lml[2];
    int i = 0;
    for (const std::string optimizer : {"nlopt-lbfgs", "ceres-lbfgs"}) {
      SCOPED_TRACE(name + " with " + optimizer);
      const auto result = train_hyperparameters(*kernel, X, Y, options_for(optimizer, 2));
      ASSERT_TRUE(result.usable()) << result.message;
      lml[i++] = result.log_marginal_likelihood;
      EXPECT_GE(result.log_marginal_likelihood, sklearn_lml - 1e-4 * std::abs(sklearn_lml));
      std::cout << "[ training ] " << name << " " << optimizer << ": LML "
                << result.log_marginal_likelihood << " (scikit-learn " << sklearn_lml << "), "
                << result.evaluations << " evaluations, " << result.seconds << " s\n";
    }
    EXPECT_NEAR(lml[0], lml[1], 1e-4 * std::abs(lml[0])) << name;
  }
}

TEST(Training, SameSeedGivesTheSameThetaBitForBitWhateverTheThreadCount) {
  const auto fixtures = ilosa::testing::load_sklearn_fixtures();
  const auto& c = fixtures.at("trained").at(0);
  const Eigen::MatrixXd X = ilosa::testing::to_matrix(c.at("X"));
  const Eigen::MatrixXd Y = ilosa::testing::to_matrix(c.at("Y"));
  auto kernel = kernels::make_kernel("ilosa");
  for (const std::string optimizer : {"nlopt-lbfgs", "ceres-lbfgs"}) {
    const auto one = train_hyperparameters(*kernel, X, Y, options_for(optimizer, 1));
    const auto again = train_hyperparameters(*kernel, X, Y, options_for(optimizer, 1));
    const auto two = train_hyperparameters(*kernel, X, Y, options_for(optimizer, 2));
    EXPECT_EQ(one.kernel->log_hyperparameters(), again.kernel->log_hyperparameters()) << optimizer;
    EXPECT_EQ(one.kernel->log_hyperparameters(), two.kernel->log_hyperparameters()) << optimizer;
    EXPECT_EQ(one.log_marginal_likelihood, two.log_marginal_likelihood) << optimizer;
    EXPECT_EQ(one.evaluations, two.evaluations) << optimizer;
  }
}

TEST(Training, AFailedCholeskyIsAnInfinitelyBadPointNotACrash) {
  // Three samples at one place and no noise: every θ gives a singular matrix.
  const Eigen::MatrixXd X = Eigen::MatrixXd::Zero(3, 1);
  const Eigen::MatrixXd Y = Eigen::MatrixXd::Ones(3, 1);
  TrainingOptions options = options_for("nlopt-lbfgs");
  options.restarts = 2;
  options.jitter.initial_jitter = 0;
  options.jitter.max_attempts = 1;
  const auto result = train_hyperparameters(*kernels::make_kernel("const*rbf"), X, Y, options);
  EXPECT_FALSE(result.usable());
  EXPECT_EQ(result.kernel, nullptr);
  EXPECT_GT(result.failed_evaluations, 0);
}

TEST(Training, BadOptionsAreRejected) {
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 2), Y = Eigen::MatrixXd::Random(5, 1);
  TrainingOptions options;
  options.optimizer = "gradient-descent";
  EXPECT_THROW(train_hyperparameters(*kernels::make_kernel("rbf"), X, Y, options), InvalidInput);
  options = TrainingOptions{};
  options.restarts = -1;
  EXPECT_THROW(train_hyperparameters(*kernels::make_kernel("rbf"), X, Y, options), InvalidInput);
}

}  // namespace
}  // namespace ilosa::gp
