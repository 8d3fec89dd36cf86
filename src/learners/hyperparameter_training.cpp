#include "learners/hyperparameter_training.hpp"

#include "common/errors.hpp"
#include "gp/exact_lml.hpp"

namespace ilosa::learners {

HyperparameterTrainingSummary train_hyperparameters(kernels::Kernel& kernel,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                    const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                                    const HyperparameterTrainingOptions& options) {
  require(options.optimizer == "none", "hyper-parameter training with optimizer '",
          options.optimizer,
          "' is not available in this build yet: the GP training entry point (gp/training.hpp) "
          "has not landed. Use optimizer 'none' with trained values in the kernel spec.");
  gp::JitterOptions jitter;
  jitter.initial_jitter = options.jitter;
  HyperparameterTrainingSummary summary;
  summary.optimizer = "none";
  summary.log_marginal_likelihood =
      gp::exact_log_marginal_likelihood(kernel, X, Y, jitter, nullptr);
  summary.message = "kept the kernel spec's hyper-parameters (optimizer 'none')";
  return summary;
}

}  // namespace ilosa::learners
