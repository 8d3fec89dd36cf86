#include "lasa/dynamical_system.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <thread>

#include "common/errors.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/regressor_registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/impedance_shaping.hpp"
#include "learners/stabilizer.hpp"

namespace ilosa::lasa {

GpDynamicalSystem::GpDynamicalSystem(std::unique_ptr<gp::Regressor> fitted)
    : gp_(std::move(fitted)) {
  ILOSA_DEMAND(gp_ != nullptr);
  require(gp_->input_dimension() == 2 && gp_->output_dimension() == 2,
          "lasa: the dynamical system needs a GP from 2-D positions to 2-D velocities, got ",
          gp_->input_dimension(), " → ", gp_->output_dimension());
  prediction_ = gp_->make_point_prediction();
}

void GpDynamicalSystem::calibrate_stabilizer(const std::string& name, double max_speed_m_per_s) {
  require(std::isfinite(max_speed_m_per_s) && max_speed_m_per_s > 0,
          "lasa: stabilizer_max_speed_m_per_s must be > 0, got ", max_speed_m_per_s);
  learners::stabilizer_registry().require_known(name, "lasa: stabilizer");
  auto stabilizer = learners::make_stabilizer(name);
  stabilizer->calibrate(*gp_, max_speed_m_per_s);
  stabilizer_ = std::move(stabilizer);
}

Eigen::Vector2d GpDynamicalSystem::velocity(const Eigen::Vector2d& x,
                                            const FieldTerms& terms) const {
  gp_->predict_point(x, prediction_);
  Eigen::Vector2d v = prediction_.mean.head<2>();
  if (terms.modulation)
    v *= learners::uncertainty_stiffness_factor(prediction_.latent_variance, prior_variance(),
                                                terms.modulation_threshold);
  if (terms.stabilizer && stabilizer_) stabilizer_->add_pull(prediction_, v);
  return v;
}

Eigen::Vector2d GpDynamicalSystem::stabilizing_velocity(const Eigen::Vector2d& x) const {
  // From −0, the exact additive identity, so that this is the pull itself (learners::Stabilizer).
  Eigen::Vector2d pull = Eigen::Vector2d::Constant(-0.0);
  if (!stabilizer_) return Eigen::Vector2d::Zero();
  gp_->predict_point(x, prediction_);
  stabilizer_->add_pull(prediction_, pull);
  return pull;
}

double GpDynamicalSystem::variance(const Eigen::Vector2d& x) const {
  gp_->predict_point(x, prediction_);
  return prediction_.latent_variance;
}

LearnedSystem learn_dynamical_system(const TrainingSet& set, const LasaConfig& config) {
  config.validate();
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();

  auto kernel = kernels::make_kernel(config.kernel);
  kernel->bind_input_dimension(2);
  gp::TrainingOptions options;
  options.optimizer = config.optimizer;
  options.restarts = config.restarts;
  options.optimizer_options.relative_function_tolerance = config.optimizer_function_tolerance;
  options.optimizer_options.gradient_tolerance = config.optimizer_gradient_tolerance;
  options.optimizer_options.max_evaluations = config.optimizer_max_evaluations;
  options.seed = config.seed;
  options.threads = config.threads > 0
                        ? config.threads
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.jitter.initial_jitter = config.jitter;
  options.regressor = config.regressor;
  options.sparse.inducing = config.inducing;
  // One BLAS thread: the restarts run in parallel instead, and θ must not depend on threads.
  gp::set_blas_threads(1);
  auto training = gp::train_hyperparameters(*kernel, set.X, set.Y, options);
  if (!training.usable())
    throw NumericalError("lasa: hyper-parameter training found no usable optimum (" +
                         hyperopt::to_string(training.status) + ": " + training.message + ")");

  gp::RegressorOptions regressor_options;
  regressor_options.exact.jitter = options.jitter;
  regressor_options.sparse.jitter = options.jitter;
  regressor_options.sparse.inducing_inputs = training.inducing_inputs;
  auto regressor = gp::make_regressor(config.regressor, regressor_options);
  regressor->fit(*training.kernel, set.X, set.Y);

  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return LearnedSystem{GpDynamicalSystem(std::move(regressor)), std::move(training), wall, cpu};
}

}  // namespace ilosa::lasa
