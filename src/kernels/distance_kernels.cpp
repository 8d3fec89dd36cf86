#include "kernels/distance_kernels.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::kernels {
namespace {

// Default bounds follow scikit-learn's (1e-5, 1e5).
constexpr std::pair<double, double> kDefaultBounds{1e-5, 1e5};

ParameterSetting read_length_scale(KernelArguments& args) {
  ParameterSetting setting;
  setting.values = args.take_values("length_scale", {1.0});
  std::tie(setting.lower, setting.upper) = args.take_bounds("bounds", kDefaultBounds);
  return setting;
}

bool read_ard(KernelArguments& args) {
  const bool ard = args.take_flag("ard");
  const bool iso = args.take_flag("iso");
  require(!(ard && iso), "kernel spec: '", args.kernel_name(), "' at position ", args.position(),
          " cannot be both 'ard' and 'iso'");
  return ard;
}

template <typename KernelType>
std::unique_ptr<Kernel> make_simple(KernelArguments& args) {
  const bool ard = read_ard(args);
  const auto length_scale = read_length_scale(args);
  args.require_all_taken();
  return std::make_unique<KernelType>(ard, length_scale);
}

}  // namespace

// --- rbf -------------------------------------------------------------------------------------
RbfKernel::RbfKernel(bool ard, const ParameterSetting& length_scale)
    : DistanceKernel("rbf", ard, length_scale) {}

std::unique_ptr<Kernel> RbfKernel::clone() const {
  auto copy = std::make_unique<RbfKernel>(*this);
  return copy;
}

void RbfKernel::profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
                        Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
  k = (-0.5 * r2).exp();
  if (dk_dr2) *dk_dr2 = -0.5 * k;
}

// --- matern32 --------------------------------------------------------------------------------
Matern32Kernel::Matern32Kernel(bool ard, const ParameterSetting& length_scale)
    : DistanceKernel("matern32", ard, length_scale) {}

std::unique_ptr<Kernel> Matern32Kernel::clone() const {
  return std::make_unique<Matern32Kernel>(*this);
}

void Matern32Kernel::profile(const Eigen::Ref<const Eigen::ArrayXd>& r2,
                             Eigen::Ref<Eigen::ArrayXd> k,
                             Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
  const double s3 = std::sqrt(3.0);
  if (dk_dr2) {
    // df/dr = −3 r e^{−√3 r}, so df/dr² = −(3/2) e^{−√3 r}: finite at r = 0. The exponential
    // is computed once (k may alias r2: each entry is read before it is written).
    *dk_dr2 = (-s3 * r2.sqrt()).exp();
    k = (1.0 + s3 * r2.sqrt()) * *dk_dr2;
    *dk_dr2 *= -1.5;
  } else {
    k = (1.0 + s3 * r2.sqrt()) * (-s3 * r2.sqrt()).exp();
  }
}

// --- matern52 --------------------------------------------------------------------------------
Matern52Kernel::Matern52Kernel(bool ard, const ParameterSetting& length_scale)
    : DistanceKernel("matern52", ard, length_scale) {}

std::unique_ptr<Kernel> Matern52Kernel::clone() const {
  return std::make_unique<Matern52Kernel>(*this);
}

void Matern52Kernel::profile(const Eigen::Ref<const Eigen::ArrayXd>& r2,
                             Eigen::Ref<Eigen::ArrayXd> k,
                             Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
  const double s5 = std::sqrt(5.0);
  if (dk_dr2) {
    // df/dr = −(5/3) r (1 + √5 r) e^{−√5 r}, so df/dr² = −(5/6)(1 + √5 r) e^{−√5 r}.
    *dk_dr2 = (-5.0 / 6.0) * (1.0 + s5 * r2.sqrt()) * (-s5 * r2.sqrt()).exp();
  }
  k = (1.0 + s5 * r2.sqrt() + (5.0 / 3.0) * r2) * (-s5 * r2.sqrt()).exp();
}

// --- rq --------------------------------------------------------------------------------------
RationalQuadraticKernel::RationalQuadraticKernel(bool ard, const ParameterSetting& length_scale,
                                                 const ParameterSetting& alpha)
    : DistanceKernel("rq", ard, length_scale),
      alpha_(alpha.values.at(0)),
      alpha_lower_(alpha.lower),
      alpha_upper_(alpha.upper) {
  require(alpha.values.size() == 1, "kernel 'rq': alpha takes one value, got ",
          alpha.values.size());
  require(alpha_ > 0 && within_bounds(alpha_, alpha_lower_, alpha_upper_),
          "kernel 'rq': alpha must be > 0 and inside its bounds [", alpha_lower_, ", ",
          alpha_upper_, "], got ", alpha_);
  alpha_ = onto_bounds(alpha_, alpha_lower_, alpha_upper_);
}

std::unique_ptr<Kernel> RationalQuadraticKernel::clone() const {
  return std::make_unique<RationalQuadraticKernel>(*this);
}

void RationalQuadraticKernel::profile(const Eigen::Ref<const Eigen::ArrayXd>& r2,
                                      Eigen::Ref<Eigen::ArrayXd> k,
                                      Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
  if (dk_dr2) *dk_dr2 = -0.5 * (1.0 + r2 / (2.0 * alpha_)).pow(-alpha_ - 1.0);
  k = (1.0 + r2 / (2.0 * alpha_)).pow(-alpha_);
}

std::vector<Hyperparameter> RationalQuadraticKernel::shape_parameters() const {
  return {{"rq.alpha", alpha_, alpha_lower_, alpha_upper_}};
}

void RationalQuadraticKernel::assign_log_shape_parameters(const double* log_theta) {
  alpha_ = std::exp(log_theta[0]);
}

void RationalQuadraticKernel::shape_gradient(int /*index*/,
                                             const Eigen::Ref<const Eigen::ArrayXd>& r2,
                                             const Eigen::Ref<const Eigen::ArrayXd>& k,
                                             Eigen::Ref<Eigen::ArrayXd> out) const {
  // ln k = −α ln b with b = 1 + r²/(2α); ∂ ln k/∂α = −ln b + (r²/(2α))/b.
  const Eigen::ArrayXd b = 1.0 + r2 / (2.0 * alpha_);
  out = k * alpha_ * (-b.log() + (r2 / (2.0 * alpha_)) / b);
}

int RationalQuadraticKernel::set_shape_bounds(const std::string& group, double lower,
                                              double upper) {
  if (group != "rq.alpha") return 0;
  check_new_bounds(group, lower, upper);
  alpha_lower_ = lower;
  alpha_upper_ = upper;
  alpha_ = std::min(std::max(alpha_, lower), upper);
  return 1;
}

std::string RationalQuadraticKernel::shape_spec() const {
  return ",alpha=" + format_number(alpha_) + ",alpha_bounds=[" + format_number(alpha_lower_) + "," +
         format_number(alpha_upper_) + "]";
}

// --- wendland --------------------------------------------------------------------------------
WendlandKernel::WendlandKernel(bool ard, const ParameterSetting& length_scale)
    : DistanceKernel("wendland", ard, length_scale) {}

std::unique_ptr<Kernel> WendlandKernel::clone() const {
  return std::make_unique<WendlandKernel>(*this);
}

int WendlandKernel::exponent() const {
  require(input_dimension() > 0,
          "kernel 'wendland' needs its input dimension (bind_input_dimension) before use");
  return input_dimension() / 2 + 3;
}

void WendlandKernel::profile(const Eigen::Ref<const Eigen::ArrayXd>& r2,
                             Eigen::Ref<Eigen::ArrayXd> k,
                             Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
  const double e = exponent();
  // df/dr = −e(e+1) r (1−r)^{e−1}, so df/dr² = −e(e+1)/2 · (1−r)^{e−1} inside the support.
  if (dk_dr2) {
    *dk_dr2 = (-0.5 * e * (e + 1.0)) * (1.0 - r2.sqrt()).max(0.0).pow(e - 1.0);
  }
  k = (1.0 - r2.sqrt()).max(0.0).pow(e) * (e * r2.sqrt() + 1.0);
}

std::unique_ptr<Kernel> make_rbf(KernelArguments& args) { return make_simple<RbfKernel>(args); }
std::unique_ptr<Kernel> make_matern32(KernelArguments& args) {
  return make_simple<Matern32Kernel>(args);
}
std::unique_ptr<Kernel> make_matern52(KernelArguments& args) {
  return make_simple<Matern52Kernel>(args);
}
std::unique_ptr<Kernel> make_wendland(KernelArguments& args) {
  return make_simple<WendlandKernel>(args);
}
std::unique_ptr<Kernel> make_rq(KernelArguments& args) {
  const bool ard = read_ard(args);
  const auto length_scale = read_length_scale(args);
  ParameterSetting alpha;
  alpha.values = {args.take_value("alpha", 1.0)};
  std::tie(alpha.lower, alpha.upper) = args.take_bounds("alpha_bounds", kDefaultBounds);
  args.require_all_taken();
  return std::make_unique<RationalQuadraticKernel>(ard, length_scale, alpha);
}

KernelSupport WendlandKernel::support(int dimension) const {
  // The profile is zero from a scaled distance of 1 on: the length scale is the support radius.
  const Eigen::VectorXd& l = length_scales();
  return {KernelSupport::Kind::kCompact,
          l.size() == dimension ? l : Eigen::VectorXd::Constant(dimension, l(0))};
}

}  // namespace ilosa::kernels
