#include "gp/training.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <unistd.h>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "gp/large_buffers.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "hyperopt/registry.hpp"

namespace ilosa::gp {
namespace {

/// −log p(Y | X, θ) as a function of log θ, for a minimiser. One instance per thread: it owns
/// its kernel copy; the data are shared read-only.
class NegativeLogMarginalLikelihood final : public hyperopt::Objective {
 public:
  NegativeLogMarginalLikelihood(const kernels::Kernel& kernel,
                                const Eigen::Ref<const Eigen::MatrixXd>& X,
                                const Eigen::Ref<const Eigen::MatrixXd>& Y, JitterOptions jitter)
      : kernel_(kernel.clone()), X_(X), Y_(Y), jitter_(jitter) {}

  int dimension() const override { return kernel_->num_hyperparameters(); }

  double evaluate(const Eigen::VectorXd& log_theta, Eigen::VectorXd& gradient) override {
    kernel_->set_log_hyperparameters(log_theta);
    try {
      const double lml = exact_log_marginal_likelihood(*kernel_, X_, Y_, jitter_, &gradient_,
                                                       nullptr, &workspace_);
      gradient = -gradient_;
      return std::isfinite(lml) ? -lml : std::numeric_limits<double>::infinity();
    } catch (const NumericalError&) {
      return std::numeric_limits<double>::infinity();  // not positive definite: infinitely bad
    }
  }

 private:
  std::unique_ptr<kernels::Kernel> kernel_;
  Eigen::Ref<const Eigen::MatrixXd> X_, Y_;
  JitterOptions jitter_;
  Eigen::VectorXd gradient_;
  ExactLmlWorkspace workspace_;  // the N × N buffers, reused by every evaluation of this start
};

/// The negated objective of a named regressor (sparse-vfe: Titsias's bound; sparse-fitc: the
/// FITC evidence, both for fixed inducing inputs in `options`; compact: its likelihood).
class NegativeRegressorObjective final : public hyperopt::Objective {
 public:
  NegativeRegressorObjective(const kernels::Kernel& kernel,
                             const Eigen::Ref<const Eigen::MatrixXd>& X,
                             const Eigen::Ref<const Eigen::MatrixXd>& Y, const std::string& name,
                             const RegressorOptions& options)
      : kernel_(kernel.clone()), X_(X), Y_(Y), gp_(make_regressor(name, options)) {}

  int dimension() const override { return kernel_->num_hyperparameters(); }

  double evaluate(const Eigen::VectorXd& log_theta, Eigen::VectorXd& gradient) override {
    kernel_->set_log_hyperparameters(log_theta);
    try {
      gp_->fit(*kernel_, X_, Y_);
      const double bound = gp_->log_marginal_likelihood();
      gradient = -gp_->log_marginal_likelihood_gradient();
      return std::isfinite(bound) && gradient.allFinite() ? -bound
                                                          : std::numeric_limits<double>::infinity();
    } catch (const NumericalError&) {
      return std::numeric_limits<double>::infinity();  // K_uu not positive definite
    }
  }

 private:
  std::unique_ptr<kernels::Kernel> kernel_;
  Eigen::Ref<const Eigen::MatrixXd> X_, Y_;
  std::unique_ptr<Regressor> gp_;
};

/// Refuses an exact-GP training whose N × N matrices cannot fit in this machine's memory, before
/// any is allocated: without it a large N ends minutes later in std::bad_alloc, or in swapping.
/// Each objective (one per thread) holds about three N × N doubles: K, its Cholesky factor, and
/// the gradient's K⁻¹ − ααᵀ.
void require_exact_fits_in_memory(Eigen::Index n, int threads) {
  const double per_matrix = 8.0 * static_cast<double>(n) * static_cast<double>(n);
  const double needed = 3.0 * per_matrix * std::max(threads, 1);
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return;  // unknown: let the allocator decide
  const double available = static_cast<double>(pages) * static_cast<double>(page_size);
  require(needed <= available, "training: the exact GP on N = ", n, " samples needs about ",
          needed / 1e9, " GB (3 N x N matrices per thread, ", threads,
          " thread(s)), more than the ", available / 1e9,
          " GB of this machine; use a sparse or compact regressor, fewer samples or fewer threads");
}

}  // namespace

void TrainingOptions::validate() const {
  optimizer_options.validate();
  jitter.validate();
  require(restarts >= 0 && restarts <= 10000, "training: restarts must be in [0, 10000], got ",
          restarts);
  require(threads >= 1 && threads <= 256, "training: threads must be in [1, 256], got ", threads);
  regressor_registry().require_known(regressor, "training");
  if (regressor_capabilities(regressor).uses_inducing_inputs) sparse.validate();
}

TrainingResult train_hyperparameters(const kernels::Kernel& initial,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const TrainingOptions& options) {
  options.validate();
  validate_training_data(X, Y);
  // The exact GP's likelihood is evaluated densely by the fused objective; every other regressor
  // (the inducing-point bounds, the compact GP's likelihood with its seeded trace estimate,
  // docs/sparse-gp.md) is fitted at each θ and asked for its own objective.
  const RegressorCapabilities capabilities = regressor_capabilities(options.regressor);
  const bool own_objective = !capabilities.has_dense_exact_likelihood;
  if (!own_objective) require_exact_fits_in_memory(X.rows(), options.threads);
  retain_large_buffers();
  const auto start_time = std::chrono::steady_clock::now();
  auto kernel = initial.clone();
  kernel->bind_input_dimension(static_cast<int>(X.cols()));
  const auto optimizer = hyperopt::make_optimizer(options.optimizer, options.optimizer_options);

  hyperopt::Bounds bounds{kernel->log_lower_bounds(), kernel->log_upper_bounds()};
  const Eigen::VectorXd x0 = bounds.clamp(kernel->log_hyperparameters());
  hyperopt::MultiStartOptions multistart;
  multistart.restarts = options.restarts;
  multistart.seed = options.seed;
  multistart.threads = options.threads;
  const kernels::Kernel& prototype = *kernel;
  RegressorOptions regressor_options;
  SparseVfeOptions& sparse = regressor_options.sparse;
  sparse = options.sparse;
  sparse.jitter = options.jitter;
  const bool inducing = capabilities.uses_inducing_inputs;
  if (inducing && sparse.inducing_inputs.size() == 0) {
    sparse.inducing_inputs =
        gather_rows(X, select_inducing_indices(sparse.selection, *kernel, X, sparse.inducing));
  }
  auto summary = hyperopt::minimize_multistart(
      [&]() -> std::unique_ptr<hyperopt::Objective> {
        if (own_objective)
          return std::make_unique<NegativeRegressorObjective>(prototype, X, Y, options.regressor,
                                                              regressor_options);
        return std::make_unique<NegativeLogMarginalLikelihood>(prototype, X, Y, options.jitter);
      },
      *optimizer, bounds, x0, multistart);

  TrainingResult result;
  result.status = summary.best.status;
  result.message = summary.best.message;
  result.evaluations = summary.total_evaluations;
  for (const auto& s : summary.starts) result.failed_evaluations += s.infeasible_evaluations;
  result.cached_evaluations = summary.cache_hits;
  if (std::isfinite(summary.best.value)) {
    kernel->set_log_hyperparameters(summary.best.x);
    result.log_marginal_likelihood = -summary.best.value;
    result.kernel = std::move(kernel);
  } else {
    result.status = hyperopt::Status::failure;
    result.message = "no start reached a point where the kernel matrix is positive definite";
  }
  result.starts = std::move(summary);
  if (inducing) result.inducing_inputs = sparse.inducing_inputs;
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace ilosa::gp
