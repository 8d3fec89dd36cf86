#pragma once
// The interface every GP regressor implements (exact, sparse-vfe, sparse-fitc, compact),
// so that the learner, the training and the experiments pick one by name.
//
//   μ(x) = k*ᵀ (K + σn² I)⁻¹ Y                  (ILoSA Eq. 2; one column per output)
//   Σ(x) = k(x, x) − k*ᵀ (K + σn² I)⁻¹ k*       (Eq. 3; "latent" variance)
//   noisy variance = Σ(x) + σn²                 (what ILoSA's thresholds use, §2)
//   ∇Σ(x) = −2 (∂k*/∂x)ᵀ (K + σn² I)⁻¹ k*      (stationary kernels: ∂k(x, x)/∂x = 0)
// Inputs are N × D (one sample per row), targets N × P sharing one kernel.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "kernels/kernel.hpp"

namespace ilosa::gp {

/// Prediction at one point. Sized once by Regressor::make_point_prediction(); predict_point()
/// then fills it without allocating.
struct PointPrediction {
  Eigen::VectorXd mean;               ///< P
  double latent_variance = 0;         ///< Σ(x)
  double noisy_variance = 0;          ///< Σ(x) + noise
  Eigen::VectorXd variance_gradient;  ///< ∇Σ(x), D
};

/// Predictions at M points.
struct BatchPrediction {
  Eigen::MatrixXd mean;               ///< M × P
  Eigen::VectorXd latent_variance;    ///< M
  Eigen::VectorXd noisy_variance;     ///< M
  Eigen::MatrixXd variance_gradient;  ///< M × D (empty unless asked for)
};

class Regressor {
 public:
  Regressor() = default;
  virtual ~Regressor() = default;
  Regressor& operator=(const Regressor&) = delete;

  virtual std::string name() const = 0;
  virtual std::unique_ptr<Regressor> clone() const = 0;

  /// Conditions on (X, Y) with a copy of `kernel` (hyper-parameters fixed). Throws InvalidInput
  /// for empty data, mismatched sizes or non-finite values (naming them), NumericalError if the
  /// kernel matrix cannot be factorised.
  virtual void fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
                   const Eigen::Ref<const Eigen::MatrixXd>& Y) = 0;

  virtual void predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
                       bool with_variance_gradient) const = 0;
  /// The 1 kHz path: no heap allocation once `out` came from make_point_prediction().
  virtual void predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                             PointPrediction& out) const = 0;
  PointPrediction make_point_prediction() const;

  /// log p(Y | X, θ), summed over the outputs.
  virtual double log_marginal_likelihood() const = 0;
  /// ∂ log p / ∂ log θ, in the order of kernel().log_hyperparameters().
  virtual Eigen::VectorXd log_marginal_likelihood_gradient() const = 0;

  /// Adds one sample (x: D, y: P) without refitting from scratch.
  virtual void append(const Eigen::Ref<const Eigen::VectorXd>& x,
                      const Eigen::Ref<const Eigen::VectorXd>& y) = 0;
  /// Y += dY (N × P) without refactorising.
  virtual void add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) = 0;
  /// Y += w εᵀ (w: N, ε: P): the form of both of ILoSA's correction rules.
  virtual void add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                       const Eigen::Ref<const Eigen::VectorXd>& e) = 0;
  /// Y.row(i) += dy (P).
  virtual void add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) = 0;
  /// The N-vector c(x) with μ(x) = c(x)ᵀ Y (the mean is linear in the targets): for the exact GP
  /// (K + σ²I)⁻¹k*, for sparse-vfe K_fu Σ⁻¹ k_u/σ², etc. `out` has size() entries.
  virtual void mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                            Eigen::Ref<Eigen::VectorXd> out) const = 0;
  /// The variance a new observation adds on top of the latent variance (noise, and jitter where
  /// the regressor adds it to the training diagonal).
  virtual double observation_noise() const = 0;

  virtual Eigen::Index size() const = 0;
  virtual Eigen::Index input_dimension() const = 0;
  virtual Eigen::Index output_dimension() const = 0;
  virtual const kernels::Kernel& kernel() const = 0;
  /// The N × D inputs and N × P targets currently conditioned on.
  virtual Eigen::MatrixXd inputs() const = 0;
  virtual Eigen::MatrixXd targets() const = 0;

  // Capabilities: what the learner asks of a regressor, instead of probing its type.
  /// The M × D inducing inputs a sparse regressor conditions through (a model file stores
  /// them); empty for a regressor without any.
  virtual Eigen::MatrixXd inducing_inputs() const { return {}; }
  /// Whether the regressor conditions through inducing inputs given before fit()
  /// (SparseVfeOptions::inducing_inputs): training chooses them once from the initial kernel and
  /// holds them fixed while it searches θ, and the learner fits with the same ones.
  virtual bool uses_inducing_inputs() const { return false; }
  /// Whether log_marginal_likelihood() is the exact GP's dense one, so that training evaluates
  /// it with the fused objective (gp/exact_lml.hpp) instead of fitting the regressor at each θ.
  virtual bool has_dense_exact_likelihood() const { return false; }
  /// Whether predict_point() leaves c(x) = mean_weights(x) behind as a by-product (the exact
  /// GP's (K + σ²I)⁻¹k*) and add_solved_rank_one_to_targets() is available: the learner's
  /// corrections then cost O(N P) instead of a solve.
  virtual bool has_point_weights() const { return false; }
  /// c(x) of the last predict_point(), valid until the GP changes or predicts again. Only when
  /// has_point_weights().
  virtual Eigen::Ref<const Eigen::VectorXd> last_point_weights() const;
  /// Y += w eᵀ when the caller also has (K + σ²I)⁻¹w (e.g. w ∝ k*, whose solve is
  /// last_point_weights()). Only when has_point_weights().
  virtual void add_solved_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                              const Eigen::Ref<const Eigen::VectorXd>& K_inverse_w,
                                              const Eigen::Ref<const Eigen::VectorXd>& e);

 protected:
  /// Copying is for clone() only (polymorphic: copy through clone, never by value).
  Regressor(const Regressor&) = default;
};

}  // namespace ilosa::gp
