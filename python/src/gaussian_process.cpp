#include "gaussian_process.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "learners/hyperparameter_training.hpp"

namespace ilosa::python {

GaussianProcessModel::GaussianProcessModel(std::unique_ptr<kernels::Kernel> kernel,
                                           std::string regressor, long inducing, double alpha)
    : initial_(std::move(kernel)),
      regressor_name_(std::move(regressor)),
      inducing_(inducing),
      alpha_(alpha) {
  require(inducing_ >= 1, "inducing: must be >= 1, got ", inducing_);
  require(alpha_ >= 0 && std::isfinite(alpha_), "alpha: must be finite and >= 0, got ", alpha_);
  // Fails early, listing the known names, for an unknown regressor or bad options.
  (void)gp::make_regressor(regressor_name_, regressor_options());
}

gp::RegressorOptions GaussianProcessModel::regressor_options() const {
  gp::RegressorOptions options;
  options.exact.jitter.initial_jitter = alpha_;
  options.sparse.jitter.initial_jitter = alpha_;
  options.sparse.inducing = inducing_;
  options.sparse.inducing_inputs = inducing_inputs_;
  options.compact.jitter = alpha_;
  return options;
}

void GaussianProcessModel::fit(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               const Eigen::Ref<const Eigen::MatrixXd>& Y,
                               const FitOptions& options) {
  gp::validate_training_data(X, Y);
  auto kernel = initial_->clone();
  if (kernel->input_dimension() != X.cols())
    kernel->bind_input_dimension(static_cast<int>(X.cols()));
  gp::TrainingResult result;
  inducing_inputs_.resize(0, 0);
  if (options.optimizer != "none") {
    gp::TrainingOptions training;
    training.optimizer = options.optimizer;
    training.restarts = options.restarts;
    training.seed = options.seed;
    training.threads = options.threads;
    training.jitter.initial_jitter = alpha_;
    // The compact GP's LML is the exact one as a function of θ (learners/hyperparameter_training).
    if (gp::regressor_capabilities(regressor_name_).uses_inducing_inputs)
      training.regressor = regressor_name_;
    training.sparse.inducing = inducing_;
    result = gp::train_hyperparameters(*kernel, X, Y, training);
    if (!result.usable()) {
      throw NumericalError("fit: no usable optimum (" + result.message + ")");
    }
    kernel = result.kernel->clone();
    inducing_inputs_ = result.inducing_inputs;
  }
  auto regressor = gp::make_regressor(regressor_name_, regressor_options());
  regressor->fit(*kernel, X, Y);
  fitted_ = std::move(regressor);
  training_ = std::move(result);
}

const gp::Regressor& GaussianProcessModel::regressor() const {
  require(fitted_ != nullptr, "GaussianProcess: not fitted yet; call fit(X, y) first");
  return *fitted_;
}

gp::Regressor& GaussianProcessModel::regressor() {
  require(fitted_ != nullptr, "GaussianProcess: not fitted yet; call fit(X, y) first");
  return *fitted_;
}

Eigen::MatrixXd GaussianProcessModel::latent_covariance(
    const Eigen::Ref<const Eigen::MatrixXd>& X_star) const {
  const auto& gp = regressor();
  require(gp.name() == "exact",
          "return_cov: only the exact regressor gives the covariance, this "
          "one is '",
          gp.name(), "'");
  require(X_star.cols() == gp.input_dimension(), "X: has ", X_star.cols(),
          " columns, the GP was fitted on ", gp.input_dimension());
  const auto& kernel = gp.kernel();
  Eigen::MatrixXd prior, cross;
  kernel.cross(X_star, X_star, prior);
  const Eigen::MatrixXd X = gp.inputs();
  kernel.cross(X_star, X, cross);  // M × N
  Eigen::MatrixXd weights(X.rows(), X_star.rows());
  for (Eigen::Index i = 0; i < X_star.rows(); ++i) {
    gp.mean_weights(X_star.row(i).transpose(), weights.col(i));
  }
  Eigen::MatrixXd covariance = prior - cross * weights;
  return 0.5 * (covariance + covariance.transpose());
}

double GaussianProcessModel::log_marginal_likelihood_at(
    const Eigen::Ref<const Eigen::VectorXd>& log_theta, Eigen::VectorXd* gradient) const {
  const auto& gp = regressor();
  auto kernel = gp.kernel().clone();
  kernel->set_log_hyperparameters(log_theta);
  // Sparse: the trained inducing inputs, or (untrained) the same selection rule on the same data.
  auto copy = gp::make_regressor(regressor_name_, regressor_options());
  copy->fit(*kernel, gp.inputs(), gp.targets());
  if (gradient != nullptr) *gradient = copy->log_marginal_likelihood_gradient();
  return copy->log_marginal_likelihood();
}

void GaussianProcessModel::append(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  const Eigen::Ref<const Eigen::VectorXd>& y) {
  auto& gp = regressor();
  require(x.size() == gp.input_dimension(), "x: expected ", gp.input_dimension(), " entries, got ",
          x.size());
  require(y.size() == gp.output_dimension(), "y: expected ", gp.output_dimension(),
          " entries, got ", y.size());
  require(x.allFinite(), "x: must be finite");
  require(y.allFinite(), "y: must be finite");
  gp.append(x, y);
}

}  // namespace ilosa::python
