// A project outside ILoSA-C++ that uses the installed package: trains and fits a GP.
#include <cmath>
#include <iostream>

#include <gp/exact_gp.hpp>
#include <gp/training.hpp>
#include <kernels/kernel_registry.hpp>

int main() {
  Eigen::MatrixXd X(30, 1), Y(30, 1);
  for (int i = 0; i < 30; ++i) {
    X(i, 0) = 0.1 * i;
    Y(i, 0) = std::sin(X(i, 0));
  }
  ilosa::gp::TrainingOptions options;
  options.restarts = 3;
  const auto trained = ilosa::gp::train_hyperparameters(
      *ilosa::kernels::make_kernel("const*rbf+white(noise=0.01,bounds=[1e-6,1])"), X, Y, options);
  ilosa::gp::ExactGp gp;
  gp.fit(*trained.kernel, X, Y);
  auto p = gp.make_point_prediction();
  gp.predict_point(Eigen::VectorXd::Constant(1, 1.05), p);
  std::cout << "sin(1.05) ~ " << p.mean(0) << " (lml " << trained.log_marginal_likelihood << ")\n";
  return std::abs(p.mean(0) - std::sin(1.05)) < 0.01 ? 0 : 1;
}
