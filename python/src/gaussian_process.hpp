#pragma once
// The state behind `ilosa.GaussianProcess`: scikit-learn's GaussianProcessRegressor habits
// (fit trains θ then conditions on the data, kernel_ is the fitted kernel, θ in log space) over
// any registered regressor. Plain C++ (no Python types), so that the bindings only convert.
#include <memory>
#include <mutex>
#include <string>

#include <Eigen/Core>

#include "gp/regressor.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/training.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::python {

struct FitOptions {
  std::string optimizer = "nlopt-lbfgs";  ///< or "none": keep the kernel's θ
  int restarts = 0;                       ///< scikit-learn's n_restarts_optimizer default
  std::uint64_t seed = 0;
  int threads = 1;
};

class GaussianProcessModel {
 public:
  GaussianProcessModel(std::unique_ptr<kernels::Kernel> kernel, std::string regressor,
                       long inducing, double alpha);

  /// Trains θ (unless the optimiser is "none"), then conditions on (X, Y).
  void fit(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::MatrixXd>& Y,
           const FitOptions& options);
  bool fitted() const { return fitted_ != nullptr; }
  /// The fitted regressor; InvalidInput if fit() has not been called.
  const gp::Regressor& regressor() const;
  gp::Regressor& regressor();

  /// The latent posterior covariance at X_star (M × M, exact regressor only).
  Eigen::MatrixXd latent_covariance(const Eigen::Ref<const Eigen::MatrixXd>& X_star) const;
  /// The LML (and gradient) at log θ on the training data, refitting a copy.
  double log_marginal_likelihood_at(const Eigen::Ref<const Eigen::VectorXd>& log_theta,
                                    Eigen::VectorXd* gradient) const;

  void append(const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Ref<const Eigen::VectorXd>& y);

  const kernels::Kernel& initial_kernel() const { return *initial_; }
  const std::string& regressor_name() const { return regressor_name_; }
  long inducing() const { return inducing_; }
  double alpha() const { return alpha_; }
  const gp::TrainingResult& training() const { return training_; }
  const Eigen::MatrixXd& inducing_inputs() const { return inducing_inputs_; }

  /// Serialises calls on one object: a fit runs without the GIL, so two Python threads could
  /// otherwise use the same regressor at once.
  std::mutex& mutex() const { return mutex_; }

 private:
  gp::RegressorOptions regressor_options() const;

  std::unique_ptr<kernels::Kernel> initial_;
  std::string regressor_name_;
  long inducing_;
  double alpha_;
  std::unique_ptr<gp::Regressor> fitted_;
  gp::TrainingResult training_;
  Eigen::MatrixXd inducing_inputs_;
  mutable std::mutex mutex_;
};

}  // namespace ilosa::python
