#include "learners/stabilizer.hpp"

#include <cmath>
#include <limits>

#include "common/errors.hpp"

namespace ilosa::learners {
namespace {

// The public code's shift of one length scale per axis is made for the RBF. A Wendland length
// scale is the support radius: one per axis puts the shifted point outside the support of its
// sample (Σ flat at the prior, ∇Σ = 0 there for planar data), so a third of it is taken, which
// keeps the point inside (√3/3 ≈ 0.58 of the support) where the variance rises.
Eigen::VectorXd calibration_shift(const kernels::Kernel& kernel, int dimension) {
  const Eigen::VectorXd shift = kernel_length_scales(kernel, dimension);
  const bool compact = kernel.support(dimension).kind == kernels::KernelSupport::Kind::kCompact;
  return compact ? Eigen::VectorXd(shift / 3) : shift;
}

class VarianceGradientStabilizer final : public Stabilizer {
 public:
  std::string name() const override { return "variance-gradient"; }

  void calibrate(const gp::Regressor& gp, double max_magnitude) override {
    require(max_magnitude > 0, "variance-gradient stabiliser: the limit (F_max) must be > 0, got ",
            max_magnitude);
    const Eigen::MatrixXd X = gp.inputs();
    const Eigen::VectorXd shift = calibration_shift(gp.kernel(), static_cast<int>(X.cols()));
    auto prediction = gp.make_point_prediction();
    double alpha = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < X.rows(); ++j) {
      gp.predict_point(X.row(j).transpose() + shift, prediction);
      const double norm = prediction.variance_gradient.norm();
      if (norm > 0) alpha = std::min(alpha, max_magnitude / norm);
    }
    require(std::isfinite(alpha),
            "variance-gradient stabiliser: the variance gradient is zero at every shifted "
            "sample, no gain can be chosen");
    alpha_ = alpha;
  }

  void add_pull(const gp::PointPrediction& prediction,
                Eigen::Ref<Eigen::VectorXd> v) const override {
    v -= alpha_ * prediction.variance_gradient.head(v.size());
  }
  double gain() const override { return alpha_; }
  void set_gain(double gain) override {
    require(std::isfinite(gain) && gain >= 0,
            "variance-gradient stabiliser: gain must be finite and >= 0, got ", gain);
    alpha_ = gain;
  }

 private:
  double alpha_ = 0;
};

class NoStabilizer final : public Stabilizer {
 public:
  std::string name() const override { return "none"; }
  void calibrate(const gp::Regressor&, double) override {}
  // Adds +0: the force() of no stabiliser is +0, not the −0 it starts from.
  void add_pull(const gp::PointPrediction&, Eigen::Ref<Eigen::VectorXd> v) const override {
    v.array() += 0.0;
  }
  double gain() const override { return 0; }
  void set_gain(double gain) override {
    require(gain == 0, "stabiliser 'none' has no gain, got ", gain);
  }
};

}  // namespace

StabilizerRegistry& stabilizer_registry() {
  static StabilizerRegistry registry("stabilizer", [](StabilizerRegistry& r) {
    r.add("none", "no stabilising force", [] { return std::make_unique<NoStabilizer>(); });
    r.add("variance-gradient", "-alpha grad Sigma(x) towards the data (Eq. 6)",
          [] { return std::make_unique<VarianceGradientStabilizer>(); });
  });
  return registry;
}

std::vector<std::string> stabilizer_names() { return stabilizer_registry().names(); }

std::unique_ptr<Stabilizer> make_stabilizer(const std::string& name) {
  return stabilizer_registry().make(name);
}

Eigen::VectorXd kernel_length_scales(const kernels::Kernel& kernel, int dimension) {
  std::vector<double> scales;
  kernel.append_length_scales(scales);
  if (scales.size() == 1) return Eigen::VectorXd::Constant(dimension, scales.front());
  require(static_cast<int>(scales.size()) == dimension, "kernel '", kernel.to_string(), "' has ",
          scales.size(), " length scales, expected 1 or ", dimension);
  return Eigen::Map<const Eigen::VectorXd>(scales.data(), dimension);
}

}  // namespace ilosa::learners
