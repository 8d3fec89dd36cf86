#pragma once
// examples/extending/variance_scaled_stabilizer.hpp: a user's own stabiliser, the pull of Eq. 6
// weighted by the variance itself: f(x) = −α Σ(x) ∇Σ(x), which is weak near the data (Σ small)
// and grows with the distance from it. α is calibrated like the library's variance-gradient
// stabiliser: the largest gain that keeps |f| <= F_max at every sample shifted by one length
// scale per axis. The gain is its whole state, so a model file restores it with set_gain().
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <common/errors.hpp>
#include <learners/stabilizer.hpp>

namespace user_stabilizers {

class VarianceScaledStabilizer final : public ilosa::learners::Stabilizer {
 public:
  std::string name() const override { return "variance-scaled"; }

  void calibrate(const ilosa::gp::Regressor& gp, double max_magnitude) override {
    const Eigen::MatrixXd X = gp.inputs();
    // Ask the kernel for its length scales (a capability), not for its type.
    const Eigen::VectorXd shift =
        ilosa::learners::kernel_length_scales(gp.kernel(), static_cast<int>(X.cols()));
    auto prediction = gp.make_point_prediction();
    double alpha = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < X.rows(); ++j) {
      gp.predict_point(X.row(j).transpose() + shift, prediction);
      const double pull = prediction.latent_variance * prediction.variance_gradient.norm();
      if (pull > 0) alpha = std::min(alpha, max_magnitude / pull);
    }
    ilosa::require(std::isfinite(alpha), "variance-scaled stabiliser: Σ ∇Σ is zero at every ",
                   "shifted sample, no gain can be chosen");
    alpha_ = alpha;
  }

  void add_pull(const ilosa::gp::PointPrediction& prediction,
                Eigen::Ref<Eigen::VectorXd> v) const override {
    // Element by element: inlined into a caller's 3-vector, Eigen's vectorised loop draws a
    // false -Warray-bounds from GCC 12.
    const double scale = alpha_ * prediction.latent_variance;
    for (Eigen::Index d = 0; d < v.size(); ++d) v(d) -= scale * prediction.variance_gradient(d);
  }

  double gain() const override { return alpha_; }
  void set_gain(double gain) override {
    ilosa::require(std::isfinite(gain) && gain >= 0,
                   "variance-scaled stabiliser: gain must be finite and >= 0, got ", gain);
    alpha_ = gain;
  }

 private:
  double alpha_ = 0;
};

/// Adds "variance-scaled" to the stabiliser registry; call once before reading configs.
inline void register_variance_scaled_stabilizer() {
  ilosa::learners::stabilizer_registry().add(
      "variance-scaled", "-alpha Sigma(x) grad Sigma(x): Eq. 6 weighted by the variance",
      [] { return std::make_unique<VarianceScaledStabilizer>(); });
}

}  // namespace user_stabilizers
