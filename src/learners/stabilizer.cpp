#include "learners/stabilizer.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "common/errors.hpp"

namespace ilosa::learners {
namespace {

// The public code's shift of one length scale per axis is made for the RBF. A Wendland length
// scale is the support radius: one per axis puts the shifted point outside the support of its
// sample (Σ flat at the prior, ∇Σ = 0 there for planar data), so a third of it is taken, which
// keeps the point inside (√3/3 ≈ 0.58 of the support) where the variance rises.
Eigen::VectorXd calibration_shift(const kernels::Kernel& kernel) {
  Eigen::VectorXd shift = kernel_length_scales(kernel, 3);
  for (const auto& h : kernel.hyperparameters())
    if (h.name.find("length_scale") != std::string::npos &&
        h.name.find("wendland") != std::string::npos)
      return shift / 3;
  return shift;
}

class VarianceGradientStabilizer final : public Stabilizer {
 public:
  std::string name() const override { return "variance-gradient"; }

  void calibrate(const gp::Regressor& gp, double max_force_n) override {
    require(max_force_n > 0, "variance-gradient stabiliser: F_max must be > 0, got ", max_force_n);
    const Eigen::MatrixXd X = gp.inputs();
    require(X.cols() == 3, "variance-gradient stabiliser: needs 3-D inputs, the GP has ", X.cols());
    const Eigen::VectorXd shift = calibration_shift(gp.kernel());
    auto prediction = gp.make_point_prediction();
    double alpha = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < X.rows(); ++j) {
      gp.predict_point(X.row(j).transpose() + shift, prediction);
      const double norm = prediction.variance_gradient.norm();
      if (norm > 0) alpha = std::min(alpha, max_force_n / norm);
    }
    require(std::isfinite(alpha),
            "variance-gradient stabiliser: the variance gradient is zero at every shifted "
            "sample, no gain can be chosen");
    alpha_ = alpha;
  }

  Eigen::Vector3d force(const gp::PointPrediction& prediction) const override {
    return -alpha_ * prediction.variance_gradient.head<3>();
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
  Eigen::Vector3d force(const gp::PointPrediction&) const override {
    return Eigen::Vector3d::Zero();
  }
  double gain() const override { return 0; }
  void set_gain(double gain) override {
    require(gain == 0, "stabiliser 'none' has no gain, got ", gain);
  }
};

using Factory = std::function<std::unique_ptr<Stabilizer>()>;

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> factories{
      {"variance-gradient", [] { return std::make_unique<VarianceGradientStabilizer>(); }},
      {"none", [] { return std::make_unique<NoStabilizer>(); }},
  };
  return factories;
}

}  // namespace

std::vector<std::string> stabilizer_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Stabilizer> make_stabilizer(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : stabilizer_names()) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("unknown stabilizer '" + name + "'; known: " + known);
  }
  return it->second();
}

Eigen::VectorXd kernel_length_scales(const kernels::Kernel& kernel, int dimension) {
  std::vector<double> scales;
  for (const auto& h : kernel.hyperparameters())
    if (h.name.find("length_scale") != std::string::npos) scales.push_back(h.value);
  if (scales.size() == 1) return Eigen::VectorXd::Constant(dimension, scales.front());
  require(static_cast<int>(scales.size()) == dimension, "kernel '", kernel.to_string(), "' has ",
          scales.size(), " length scales, expected 1 or ", dimension);
  return Eigen::Map<const Eigen::VectorXd>(scales.data(), dimension);
}

}  // namespace ilosa::learners
