#pragma once
// Stabilisers (Sec. III-C, §7): a force that pulls the robot back towards the data.
//
//   variance-gradient:  f_stable(x) = −α ∇Σ(x)                                         (Eq. 6)
//   with α chosen once after training: α = min_j F_max / |∇Σ(ξ_j + ℓ)|, the gradient evaluated
//   at every database sample shifted by one length scale per axis (the public code's recipe;
//   its gradient is twice the true one, so its α is half of ours and the force is the same).
//   For a Wendland kernel (compact support; its length scale is the support radius) the shift is
//   a third of the length scale, inside the support.
//   none:               f_stable = 0.
//
// Extension point: derive from Stabilizer, add it to stabilizer_registry() (a line in
// stabilizer.cpp, or add() from a user's code; docs/extending.md).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/registry.hpp"
#include "gp/regressor.hpp"

namespace ilosa::learners {

class Stabilizer {
 public:
  Stabilizer() = default;
  virtual ~Stabilizer() = default;
  Stabilizer(const Stabilizer&) = delete;
  Stabilizer& operator=(const Stabilizer&) = delete;

  virtual std::string name() const = 0;
  /// Chooses the gain for a trained GP (whose inputs are the database) and the force limit.
  virtual void calibrate(const gp::Regressor& gp, double max_force_n) = 0;
  /// The force at the point of `prediction` (which carries ∇Σ). Allocates nothing.
  virtual Eigen::Vector3d force(const gp::PointPrediction& prediction) const = 0;
  /// The gain (α), to save and restore a calibrated stabiliser.
  virtual double gain() const = 0;
  virtual void set_gain(double gain) = 0;
};

using StabilizerRegistry = Registry<std::unique_ptr<Stabilizer>()>;
/// The stabilisers by name ("variance-gradient", "none", and any added with add()).
StabilizerRegistry& stabilizer_registry();

/// An unknown name is an InvalidInput error listing the known ones.
std::unique_ptr<Stabilizer> make_stabilizer(const std::string& name);
std::vector<std::string> stabilizer_names();

/// The kernel's length scales per input dimension (an isotropic one broadcast); InvalidInput if
/// the kernel has none or a number that is neither 1 nor `dimension`.
Eigen::VectorXd kernel_length_scales(const kernels::Kernel& kernel, int dimension);

}  // namespace ilosa::learners
