#pragma once
// examples/extending/cauchy_kernel.hpp: a user's own kernel, written against the installed
// headers: the Cauchy kernel k = 1 / (1 + r²) of the scaled distance r (a rational quadratic
// with α = 1). It takes the spec arguments of the library's distance kernels (ard / iso,
// length_scale, bounds). As a DistanceKernel without shape parameters it also takes the exact
// GP's fused training objective (kernels/scaled_distance_form.hpp) in const*cauchy+white.
#include <memory>
#include <utility>

#include <kernels/distance_kernel.hpp>
#include <kernels/kernel_arguments.hpp>
#include <kernels/kernel_registry.hpp>

namespace user_kernels {

class CauchyKernel final : public ilosa::kernels::DistanceKernel {
 public:
  CauchyKernel(bool ard, const ilosa::kernels::ParameterSetting& length_scale)
      : DistanceKernel("cauchy", ard, length_scale) {}
  std::unique_ptr<ilosa::kernels::Kernel> clone() const override {
    return std::make_unique<CauchyKernel>(*this);
  }

 protected:
  void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
               Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const override {
    k = 1.0 / (1.0 + r2);
    if (dk_dr2) *dk_dr2 = -k.square();
  }
};

/// Adds "cauchy" to the kernel registry; call once before reading specs.
inline void register_cauchy_kernel() {
  ilosa::kernels::register_kernel(
      "cauchy", "1 / (1 + r^2) of the scaled distance (a user's kernel)",
      [](ilosa::kernels::KernelArguments& args) -> std::unique_ptr<ilosa::kernels::Kernel> {
        const bool ard = args.take_flag("ard");
        args.take_flag("iso");
        ilosa::kernels::ParameterSetting length_scale;
        length_scale.values = args.take_values("length_scale", {1.0});
        std::tie(length_scale.lower, length_scale.upper) = args.take_bounds("bounds", {1e-5, 1e5});
        args.require_all_taken();
        return std::make_unique<CauchyKernel>(ard, length_scale);
      });
}

}  // namespace user_kernels
