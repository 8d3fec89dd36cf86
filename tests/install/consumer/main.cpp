// A project outside ILoSA-C++ that uses the installed package: trains and fits a GP, and adds
// its own kernel (examples/extending/cauchy_kernel.hpp), which the spec strings and the help text
// then know.
#include <cmath>
#include <iostream>
#include <string>

#include "cauchy_kernel.hpp"

#include <gp/exact_gp.hpp>
#include <gp/training.hpp>
#include <kernels/kernel_registry.hpp>

int main() {
  user_kernels::register_cauchy_kernel();
  const std::string spec =
      ilosa::kernels::make_kernel("const*cauchy(length_scale=0.5)+white")->to_string();
  const std::string help = ilosa::kernels::kernel_help();
  std::cout << "user kernel: " << spec << "\n" << help << "\n";
  if (spec.find("cauchy(") == std::string::npos || help.find("cauchy: ") == std::string::npos)
    return 1;
  Eigen::MatrixXd X(30, 1), Y(30, 1);
  for (int i = 0; i < 30; ++i) {
    X(i, 0) = 0.1 * i;
    Y(i, 0) = std::sin(X(i, 0));
  }
  ilosa::gp::TrainingOptions options;
  options.restarts = 3;
  const auto trained = ilosa::gp::train_hyperparameters(
      *ilosa::kernels::make_kernel("const*cauchy+white(noise=0.01,bounds=[1e-6,1])"), X, Y,
      options);
  ilosa::gp::ExactGp gp;
  gp.fit(*trained.kernel, X, Y);
  auto p = gp.make_point_prediction();
  gp.predict_point(Eigen::VectorXd::Constant(1, 1.05), p);
  std::cout << "sin(1.05) ~ " << p.mean(0) << " (lml " << trained.log_marginal_likelihood << ")\n";
  return std::abs(p.mean(0) - std::sin(1.05)) < 0.01 ? 0 : 1;
}
