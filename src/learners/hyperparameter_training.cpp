#include "learners/hyperparameter_training.hpp"

#include "common/errors.hpp"
#include "gp/exact_lml.hpp"
#include "gp/training.hpp"

namespace ilosa::learners {

HyperparameterTrainingSummary train_hyperparameters(kernels::Kernel& kernel,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                                    const HyperparameterTrainingOptions& options) {
  HyperparameterTrainingSummary summary;
  summary.optimizer = options.optimizer;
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
  const gp::TrainingResult result = gp::train_hyperparameters(kernel, X, Y, training);
  if (!result.usable())
    throw NumericalError("hyper-parameter training with '" + options.optimizer +
                         "' failed: " + result.message);
  kernel.set_log_hyperparameters(result.kernel->log_hyperparameters());
  summary.optimized = true;
  summary.log_marginal_likelihood = result.log_marginal_likelihood;
  summary.message = "trained with " + options.optimizer + " (" + std::to_string(options.restarts) +
                    " restarts, " + std::to_string(result.evaluations) + " evaluations, " +
                    std::to_string(result.seconds) + " s): " + result.message;
  return summary;
}

}  // namespace ilosa::learners
