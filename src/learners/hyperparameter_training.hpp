#pragma once
// The one call that trains a kernel's hyper-parameters for the learner (Alg. 1: after the
// demonstration, maximise the log marginal likelihood). Everything else in the learner only
// *fits* with fixed hyper-parameters.
//
// Backends come from gp::train_hyperparameters (gp/training.hpp, on the hyperopt registry:
// "nlopt-lbfgs", "ceres-lbfgs"); "none" keeps the kernel spec's values. An unknown backend is an
// InvalidInput error listing the known ones; a run with no usable result is a NumericalError.
//
// The objective follows the regressor: "sparse-vfe" maximises Titsias's bound and "sparse-fitc"
// the FITC evidence, with inducing inputs chosen once from the initial kernel (returned, so that
// the learner fits with the same ones); "exact" and "compact" maximise the exact log marginal
// likelihood (for "compact" that is the same function of θ as its own, evaluated densely: the
// trainer has no sparse-factor objective, so training a compact learner costs O(N³)). With
// "none" a non-exact regressor is fitted once here to report its objective (and, sparse, to fix
// the inducing inputs the learner then fits with).
#include <string>

#include <Eigen/Core>

#include "gp/regressor_registry.hpp"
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
  /// The regressor whose objective is maximised (gp::regressor_names()).
  std::string regressor = "exact";
  /// Its options (sparse: M and the selection; their jitter is `jitter`).
  gp::RegressorOptions regressor_options;
};

struct HyperparameterTrainingSummary {
  bool optimized = false;              ///< whether an optimiser changed θ
  std::string optimizer;               ///< the backend used ("none")
  double log_marginal_likelihood = 0;  ///< at the final θ
  std::string message;
  /// sparse-vfe, sparse-fitc: the M × D inducing inputs of the objective (fit with these);
  /// empty for the other regressors.
  Eigen::MatrixXd inducing_inputs;
};

/// Trains `kernel` in place on (X, Y) and reports what happened.
HyperparameterTrainingSummary train_hyperparameters(kernels::Kernel& kernel,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                                    const HyperparameterTrainingOptions& options);

}  // namespace ilosa::learners
