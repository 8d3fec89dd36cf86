#pragma once
// examples/extending/half_step_rule.hpp: a user's own database update rule, the kernel-scaled
// rule with half its step: dY = ½ k*(ξ, x) / Σ_max · εᵀ. Rank one (w = ½ k* / Σ_max), so the GP
// updates in O(N²); it reads no posterior weights, so a sparse regressor need not compute them.
#include <memory>
#include <string>

#include <learners/update_rule.hpp>

namespace user_rules {

class HalfStepRule final : public ilosa::learners::UpdateRule {
 public:
  std::string name() const override { return "half-kernel-scaled"; }
  bool uses_posterior_weights() const override { return false; }
  bool target_direction(const ilosa::learners::CorrectionContext& context,
                        Eigen::Ref<Eigen::VectorXd> w) const override {
    w = 0.5 * context.cross_covariance / context.prior_variance;
    return true;
  }
  void target_change(const ilosa::learners::CorrectionContext& context,
                     const Eigen::Ref<const Eigen::VectorXd>& epsilon,
                     Eigen::Ref<Eigen::MatrixXd> dY) const override {
    dY.noalias() = (0.5 * context.cross_covariance / context.prior_variance) * epsilon.transpose();
  }
};

/// Adds "half-kernel-scaled" to the update-rule registry; call once before reading configs.
inline void register_half_step_rule() {
  ilosa::learners::update_rule_registry().add(
      "half-kernel-scaled", "kernel-scaled with half the step (a user's rule)",
      [](const ilosa::learners::UpdateRuleOptions&) { return std::make_unique<HalfStepRule>(); });
}

}  // namespace user_rules
