#pragma once
// Stabilisers (Sec. III-C, §7): a pull back towards the data: a force on the robot (the learner,
// 3-D inputs, limited by F_max in N) or a velocity of a LASA field (2-D inputs, limited by a
// speed in m/s). The recipes work in the GP's input dimension D.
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
  /// Chooses the gain for a trained GP (whose inputs, D of them, are the database) and the limit
  /// of the pull's magnitude (a force in N for the learner, a speed in m/s for a LASA field).
  virtual void calibrate(const gp::Regressor& gp, double max_magnitude) = 0;
  /// Adds the pull at the point of `prediction` (which carries ∇Σ) to `v`, a vector of the GP's
  /// input dimension (a LASA field adds it to the learned velocity). Allocates nothing.
  virtual void add_pull(const gp::PointPrediction& prediction,
                        Eigen::Ref<Eigen::VectorXd> v) const = 0;
  /// The learner's force (3-D inputs): the pull alone. It is added to −0, the exact additive
  /// identity of floating point (x + (−0) = x for every x, zeros included), so that it is the
  /// pull bit for bit.
  Eigen::Vector3d force(const gp::PointPrediction& prediction) const {
    Eigen::Vector3d f = Eigen::Vector3d::Constant(-0.0);
    add_pull(prediction, f);
    return f;
  }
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
