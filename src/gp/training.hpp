#pragma once
// Hyper-parameter training: maximise the log marginal likelihood over log θ inside the kernel's
// bounds with a registered optimiser backend (hyperopt), from the kernel's initial θ and from
// `restarts` seeded random starts. Training = optimising θ; fitting (ExactGp::fit) = conditioning
// on the data with θ fixed.
//
//   gp::TrainingOptions options;            // nlopt-lbfgs, 20 restarts, seed 0
//   auto result = gp::train_hyperparameters(*kernels::make_kernel("ilosa"), X, Y, options);
//   gp.fit(*result.kernel, X, Y);
#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "gp/dense_cholesky.hpp"
#include "gp/sparse_vfe.hpp"
#include "hyperopt/multistart.hpp"
#include "hyperopt/optimizer_options.hpp"
#include "hyperopt/status.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::gp {

struct TrainingOptions {
  /// A registered optimiser: hyperopt::optimizer_names() ("nlopt-lbfgs", "ceres-lbfgs").
  std::string optimizer = "nlopt-lbfgs";
  /// Per-start limits and tolerances of the optimiser.
  hyperopt::OptimizerOptions optimizer_options;
  /// Random restarts on top of the initial θ (ILoSA's reference: 20), log-uniform in the bounds.
  int restarts = 20;
  /// Seed of the restart points; the same seed gives the same θ bit for bit.
  std::uint64_t seed = 0;
  /// Threads running the starts (1 = serial); the result does not depend on it.
  int threads = 1;
  /// The diagonal jitter of the factorisations (ILoSA: 1e-10).
  JitterOptions jitter;
  /// The objective: "exact" (the log marginal likelihood), "sparse-vfe" (Titsias's bound,
  /// gp/sparse_vfe.hpp) or "sparse-fitc" (the FITC evidence, gp/sparse_fitc.hpp); the sparse ones
  /// choose the inducing inputs once from the initial kernel and then hold them fixed, so that
  /// the objective is a smooth function of θ.
  std::string regressor = "exact";
  /// Options of "sparse-vfe" and "sparse-fitc" (their jitter is taken from `jitter` above).
  SparseVfeOptions sparse;
  void validate() const;
};

struct TrainingResult {
  std::unique_ptr<kernels::Kernel> kernel;              ///< the kernel with the best θ found
  double log_marginal_likelihood = 0;                   ///< at that θ
  hyperopt::Status status = hyperopt::Status::failure;  ///< of the best start
  std::string message;
  int evaluations = 0;                 ///< objective evaluations over all starts
  int failed_evaluations = 0;          ///< of which the kernel matrix could not be factorised
  int cached_evaluations = 0;          ///< of which answered from the multi-start's shared cache
  double seconds = 0;                  ///< wall time
  hyperopt::MultiStartSummary starts;  ///< every start's summary
  /// "sparse-vfe", "sparse-fitc": the M × D inducing inputs the bound was trained with (fit with
  /// the same ones through SparseVfeOptions::inducing_inputs); empty for "exact".
  Eigen::MatrixXd inducing_inputs;
  bool usable() const { return kernel != nullptr && hyperopt::is_usable(status); }
};

/// Trains the hyper-parameters of `initial` on (X, Y) (N × D, N × P). Throws InvalidInput for bad
/// data or options (naming them); a failed Cholesky at a trial θ counts as an infinitely bad
/// point, never as an error.
TrainingResult train_hyperparameters(const kernels::Kernel& initial,
                                     const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& Y,
                                     const TrainingOptions& options);

}  // namespace ilosa::gp
