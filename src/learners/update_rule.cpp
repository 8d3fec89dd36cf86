#include "learners/update_rule.hpp"

#include "common/errors.hpp"

namespace ilosa::learners {
namespace {

// Eq. 4: Y ← Y + A⁺ ε with A = k*ᵀ(K + σn² I)⁻¹ a row, so A⁺ = Aᵀ / (A Aᵀ) (no SVD needed);
// unclipped, the posterior mean at x moves by exactly A A⁺ ε = ε.
class PseudoInverseRule final : public UpdateRule {
 public:
  explicit PseudoInverseRule(bool clip) : clip_(clip) {}
  std::string name() const override { return "pseudo-inverse"; }
  bool target_direction(const CorrectionContext& context,
                        Eigen::Ref<Eigen::VectorXd> w) const override {
    const auto& a = context.posterior_weights;
    const double squared_norm = a.squaredNorm();
    if (!(squared_norm > 0)) {  // the pseudo-inverse of a zero row is zero
      w.setZero();
      return true;
    }
    for (Eigen::Index j = 0; j < a.size(); ++j) {
      const double a_plus = a(j) / squared_norm;
      w(j) = clip_ ? std::min(1.0, std::max(-1.0, a_plus)) : a_plus;
    }
    return true;
  }
  void target_change(const CorrectionContext& context,
                     const Eigen::Ref<const Eigen::VectorXd>& epsilon,
                     Eigen::Ref<Eigen::MatrixXd> dY) const override {
    const auto& a = context.posterior_weights;
    const double squared_norm = a.squaredNorm();
    if (!(squared_norm > 0)) {
      dY.setZero();
      return;
    }
    for (Eigen::Index j = 0; j < a.size(); ++j) {
      double a_plus = a(j) / squared_norm;
      if (clip_) a_plus = std::min(1.0, std::max(-1.0, a_plus));
      dY.row(j) = a_plus * epsilon.transpose();
    }
  }

 private:
  bool clip_;
};

// The public code's default (Mészáros et al., RA-L 2022): Y ← Y + ε k*ᵀ / Σ_max.
class KernelScaledRule final : public UpdateRule {
 public:
  std::string name() const override { return "kernel-scaled"; }
  bool uses_posterior_weights() const override { return false; }  // solved_direction: exact only
  bool target_direction(const CorrectionContext& context,
                        Eigen::Ref<Eigen::VectorXd> w) const override {
    w = context.cross_covariance / context.prior_variance;
    return true;
  }
  bool solved_direction(const CorrectionContext& context,
                        Eigen::Ref<Eigen::VectorXd> K_inverse_w) const override {
    K_inverse_w = context.posterior_weights / context.prior_variance;
    return true;
  }
  void target_change(const CorrectionContext& context,
                     const Eigen::Ref<const Eigen::VectorXd>& epsilon,
                     Eigen::Ref<Eigen::MatrixXd> dY) const override {
    dY.noalias() = (context.cross_covariance / context.prior_variance) * epsilon.transpose();
  }
};

// HG-DAgger-style baseline: every correction becomes a new point; existing targets never change.
class AggregateRule final : public UpdateRule {
 public:
  std::string name() const override { return "aggregate"; }
  bool uses_posterior_weights() const override { return false; }
  bool always_adds_points() const override { return true; }
  void target_change(const CorrectionContext&, const Eigen::Ref<const Eigen::VectorXd>&,
                     Eigen::Ref<Eigen::MatrixXd> dY) const override {
    dY.setZero();
  }
};

}  // namespace

UpdateRuleRegistry& update_rule_registry() {
  static UpdateRuleRegistry registry("update rule", [](UpdateRuleRegistry& r) {
    r.add("aggregate", "every correction adds a point; targets never change (HG-DAgger baseline)",
          [](const UpdateRuleOptions&) { return std::make_unique<AggregateRule>(); });
    r.add("kernel-scaled", "Y += eps k*^T / Sigma_max (the public code's default)",
          [](const UpdateRuleOptions&) { return std::make_unique<KernelScaledRule>(); });
    r.add("pseudo-inverse", "Y += A^+ eps: the mean at x moves by exactly eps (Eq. 4)",
          [](const UpdateRuleOptions& o) {
            return std::make_unique<PseudoInverseRule>(o.clip_pseudo_inverse);
          });
  });
  return registry;
}

std::vector<std::string> update_rule_names() { return update_rule_registry().names(); }

std::unique_ptr<UpdateRule> make_update_rule(const std::string& name,
                                             const UpdateRuleOptions& options) {
  return update_rule_registry().make(name, options);
}

}  // namespace ilosa::learners
