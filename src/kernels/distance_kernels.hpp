#pragma once
// The stationary kernels of the registry, each a profile f(r²) of the scaled distance
// (see distance_kernel.hpp), unit signal variance (scale with `const*`):
//   rbf       f = exp(−r²/2)
//   matern32  f = (1 + √3 r) exp(−√3 r)
//   matern52  f = (1 + √5 r + 5r²/3) exp(−√5 r)
//   rq        f = (1 + r²/(2α))^(−α)                                  (shape parameter α)
//   wendland  f = (1 − r)₊^e (e r + 1), e = ⌊D/2⌋ + 3 (Wendland's φ_{D,1}: C², positive
//             definite in R^D, zero beyond r = 1, so K is sparse; needs the input dimension)
#include <memory>

#include "kernels/distance_kernel.hpp"
#include "kernels/kernel_arguments.hpp"

namespace ilosa::kernels {

class RbfKernel final : public DistanceKernel {
 public:
  RbfKernel(bool ard, const ParameterSetting& length_scale);
  std::unique_ptr<Kernel> clone() const override;

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override;
};

class Matern32Kernel final : public DistanceKernel {
 public:
  Matern32Kernel(bool ard, const ParameterSetting& length_scale);
  std::unique_ptr<Kernel> clone() const override;

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override;
};

class Matern52Kernel final : public DistanceKernel {
 public:
  Matern52Kernel(bool ard, const ParameterSetting& length_scale);
  std::unique_ptr<Kernel> clone() const override;

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override;
};

class RationalQuadraticKernel final : public DistanceKernel {
 public:
  RationalQuadraticKernel(bool ard, const ParameterSetting& length_scale,
                          const ParameterSetting& alpha);
  std::unique_ptr<Kernel> clone() const override;

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override;
  std::vector<Hyperparameter> shape_parameters() const override;
  void assign_log_shape_parameters(const double* log_theta) override;
  void shape_gradient(int index, const Eigen::Ref<const Eigen::ArrayXd>& r2,
                      const Eigen::Ref<const Eigen::ArrayXd>& k,
                      Eigen::Ref<Eigen::ArrayXd> out) const override;
  std::string shape_spec() const override;
  int set_shape_bounds(const std::string& group, double lower, double upper) override;

 private:
  double alpha_;
  double alpha_lower_, alpha_upper_;
};

class WendlandKernel final : public DistanceKernel {
 public:
  WendlandKernel(bool ard, const ParameterSetting& length_scale);
  std::unique_ptr<Kernel> clone() const override;
  KernelSupport support(int dimension) const override;

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override;

 private:
  int exponent() const;
};

/// Factories for the registry: read the spec arguments of each kernel.
std::unique_ptr<Kernel> make_rbf(KernelArguments& args);
std::unique_ptr<Kernel> make_matern32(KernelArguments& args);
std::unique_ptr<Kernel> make_matern52(KernelArguments& args);
std::unique_ptr<Kernel> make_rq(KernelArguments& args);
std::unique_ptr<Kernel> make_wendland(KernelArguments& args);

}  // namespace ilosa::kernels
