#include "learners/hyperparameter_training.hpp"

#include "common/errors.hpp"
#include "gp/exact_lml.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "gp/training.hpp"

namespace ilosa::learners {
namespace {

// The inducing inputs the trainer would choose: from the initial kernel, by the configured rule.
Eigen::MatrixXd inducing_inputs_for(const HyperparameterTrainingOptions& options,
                                    const kernels::Kernel& kernel,
                                    const Eigen::Ref<const Eigen::MatrixXd>& X) {
  const auto& sparse = options.regressor_options.sparse;
  if (sparse.inducing_inputs.size() > 0) return sparse.inducing_inputs;
  return gp::gather_rows(X,
                         gp::select_inducing_indices(sparse.selection, kernel, X, sparse.inducing));
}

}  // namespace

HyperparameterTrainingSummary train_hyperparameters(kernels::Kernel& kernel,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                                    const HyperparameterTrainingOptions& options) {
  HyperparameterTrainingSummary summary;
  summary.optimizer = options.optimizer;
  const gp::RegressorCapabilities capabilities = gp::regressor_capabilities(options.regressor);
  const bool inducing = capabilities.uses_inducing_inputs;
  if (options.optimizer == "none" && !capabilities.has_dense_exact_likelihood) {
    // The regressor's own objective at the spec's θ (sparse: with the inducing inputs it picks).
    gp::RegressorOptions regressor_options = options.regressor_options;
    if (inducing)
      regressor_options.sparse.inducing_inputs = inducing_inputs_for(options, kernel, X);
    const auto gp = gp::make_regressor(options.regressor, regressor_options);
    gp->fit(kernel, X, Y);
    summary.log_marginal_likelihood = gp->log_marginal_likelihood();
    summary.inducing_inputs = regressor_options.sparse.inducing_inputs;
    summary.message = "kept the kernel spec's hyper-parameters (optimizer 'none'; " +
                      options.regressor + " objective)";
    return summary;
  }
  if (options.optimizer == "none") {
    gp::JitterOptions jitter;
    jitter.initial_jitter = options.jitter;
    summary.log_marginal_likelihood =
        gp::exact_log_marginal_likelihood(kernel, X, Y, jitter, nullptr);
    summary.message = "kept the kernel spec's hyper-parameters (optimizer 'none')";
    return summary;
  }
  gp::TrainingOptions training;
  training.optimizer = options.optimizer;
  training.restarts = options.restarts;
  training.seed = options.seed;
  training.jitter.initial_jitter = options.jitter;
  if (inducing) {
    training.regressor = options.regressor;
    training.sparse = options.regressor_options.sparse;
  }
  const gp::TrainingResult result = gp::train_hyperparameters(kernel, X, Y, training);
  if (!result.usable())
    throw NumericalError("hyper-parameter training with '" + options.optimizer +
                         "' failed: " + result.message);
  kernel.set_log_hyperparameters(result.kernel->log_hyperparameters());
  summary.optimized = true;
  summary.inducing_inputs = result.inducing_inputs;
  summary.log_marginal_likelihood = result.log_marginal_likelihood;
  summary.message = "trained with " + options.optimizer + " (" + std::to_string(options.restarts) +
                    " restarts, " + std::to_string(result.evaluations) + " evaluations, " +
                    std::to_string(result.seconds) + " s): " + result.message;
  return summary;
}

}  // namespace ilosa::learners
