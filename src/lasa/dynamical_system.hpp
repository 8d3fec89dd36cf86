#pragma once
// A 2-D GP dynamical system ẋ = f(x): one GP (shared kernel) from position to velocity, trained
// and fitted with the project's exact GP tools, plus ILoSA's two uncertainty tools adapted to a
// velocity field (docs/lasa.md):
//
//   f(x) = m(x) μ(x) − α ∇Σ(x)
//   m(x) = (1 − r)/(1 − θ) where r = Σ(x)/Σ_max > θ, else 1   (Eq. 7, on the learned velocity)
//   −α∇Σ(x): the stabilising prior (Eq. 6), which pulls back towards the data where μ fades;
//            a stabiliser of learners::stabilizer_registry(), calibrated by its own recipe.
//
// The modulation scales μ only: scaling the prior too would switch off the pull exactly where
// it is needed (far from the data, where r → 1).
//
//   auto learned = lasa::learn_dynamical_system(set, config);
//   learned.system.calibrate_stabilizer("variance-gradient", 0.01);
//   Eigen::Vector2d v = learned.system.velocity(x, {true, false, 0.5});
#include <memory>
#include <string>

#include <Eigen/Core>

#include "gp/regressor.hpp"
#include "gp/training.hpp"
#include "lasa/lasa_config.hpp"
#include "lasa/shape_data.hpp"
#include "learners/stabilizer.hpp"

namespace ilosa::lasa {

/// Which terms the field includes.
struct FieldTerms {
  bool stabilizer = false;
  bool modulation = false;
  double modulation_threshold = 0.5;
};

class GpDynamicalSystem {
 public:
  /// Takes a fitted regressor with 2-D inputs and 2-D targets.
  explicit GpDynamicalSystem(std::unique_ptr<gp::Regressor> fitted);
  GpDynamicalSystem(GpDynamicalSystem&&) = default;
  GpDynamicalSystem& operator=(GpDynamicalSystem&&) = default;

  /// Makes the named stabiliser (learners::stabilizer_registry()) and calibrates it on the
  /// training inputs with a speed as its limit: for "variance-gradient", α = min_j max_speed /
  /// |∇Σ(ξ_j + ℓ)| (the learner's recipe, learners/stabilizer.hpp), so that the prior's speed is
  /// at most max_speed at those points. InvalidInput for an unknown name or a speed ≤ 0.
  void calibrate_stabilizer(const std::string& name, double max_speed_m_per_s);
  /// The calibrated stabiliser's gain (α); 0 before calibrate_stabilizer().
  double stabilizer_gain() const { return stabilizer_ ? stabilizer_->gain() : 0; }

  /// f(x) with the chosen terms (m/s). Not thread-safe: one prediction workspace per system.
  Eigen::Vector2d velocity(const Eigen::Vector2d& x, const FieldTerms& terms) const;
  /// The stabilising prior alone, −α∇Σ(x) (zero before calibrate_stabilizer()).
  Eigen::Vector2d stabilizing_velocity(const Eigen::Vector2d& x) const;
  /// Σ(x), the latent variance, and the prior variance Σ_max = k(x, x).
  double variance(const Eigen::Vector2d& x) const;
  double prior_variance() const { return gp_->kernel().prior_variance(); }

  const gp::Regressor& regressor() const { return *gp_; }

 private:
  std::unique_ptr<gp::Regressor> gp_;
  mutable gp::PointPrediction prediction_;
  std::unique_ptr<learners::Stabilizer> stabilizer_;
};

struct LearnedSystem {
  GpDynamicalSystem system;
  gp::TrainingResult training;  ///< θ, LML, evaluations, status of the hyper-parameter search
  double fit_seconds = 0;       ///< wall time of training θ and fitting the GP
  double fit_cpu_seconds = 0;   ///< CPU time of the same, summed over threads
};

/// Trains θ (config.kernel, optimizer, restarts, seed, threads) and fits config.regressor.
/// Throws InvalidInput for bad options, NumericalError if no start gave a usable optimum.
LearnedSystem learn_dynamical_system(const TrainingSet& set, const LasaConfig& config);

}  // namespace ilosa::lasa
