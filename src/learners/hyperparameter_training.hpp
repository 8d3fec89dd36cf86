#pragma once
// The one call that trains a kernel's hyper-parameters for the learner (Alg. 1: after the
// demonstration, maximise the log marginal likelihood). Everything else in the learner only
// *fits* with fixed hyper-parameters.
//
// Backends come from gp::train_hyperparameters (gp/training.hpp, on the hyperopt registry:
// "nlopt-lbfgs", "ceres-lbfgs"); "none" keeps the kernel spec's values. An unknown backend is an
// InvalidInput error listing the known ones; a run with no usable result is a NumericalError.
#include <string>

#include <Eigen/Core>

#include "kernels/kernel.hpp"

namespace ilosa::learners {

struct HyperparameterTrainingOptions {
  /// Backend name, or "none" to keep the kernel's current hyper-parameters.
  std::string optimizer = "none";
  /// Random restarts (the public code: 20) and their seed.
  int restarts = 20;
  unsigned seed = 0;
  /// Diagonal jitter of the kernel matrix.
  double jitter = 1e-10;
};

struct HyperparameterTrainingSummary {
  bool optimized = false;              ///< whether an optimiser changed θ
  std::string optimizer;               ///< the backend used ("none")
  double log_marginal_likelihood = 0;  ///< at the final θ
  std::string message;
};

/// Trains `kernel` in place on (X, Y) and reports what happened.
HyperparameterTrainingSummary train_hyperparameters(kernels::Kernel& kernel,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                                    const HyperparameterTrainingOptions& options);

}  // namespace ilosa::learners
