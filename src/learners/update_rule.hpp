#pragma once
// Database update rules (Sec. III-A, §6): how a correction ε at a position x where the GP is
// certain changes the existing targets Y (N × P). Where the GP is uncertain the learner adds a
// point instead, whatever the rule (and `aggregate` always adds one).
//
// Extension point: derive from UpdateRule, implement target_change(), add it to
// update_rule_registry() (a line in update_rule.cpp, or add() from a user's code;
// docs/extending.md). Targets are clipped to the output limits by the learner afterwards.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/registry.hpp"

namespace ilosa::learners {

/// What a rule may use about the query point x.
struct CorrectionContext {
  /// k*(ξ, x), N: the noise-free cross-covariances to the database.
  Eigen::Ref<const Eigen::VectorXd> cross_covariance;
  /// A(ξ, x)ᵀ = (K + σn² I)⁻¹ k*, N (the control step computed it anyway).
  Eigen::Ref<const Eigen::VectorXd> posterior_weights;
  /// Σ_max, the prior (noisy) variance of the GP.
  double prior_variance;
};

struct UpdateRuleOptions {
  /// The public code's clip of the pseudo-inverse A⁺ to [−1, 1] (pseudo-inverse rule only).
  bool clip_pseudo_inverse = false;
};

class UpdateRule {
 public:
  UpdateRule() = default;
  virtual ~UpdateRule() = default;
  UpdateRule(const UpdateRule&) = delete;
  UpdateRule& operator=(const UpdateRule&) = delete;

  virtual std::string name() const = 0;
  /// Whether target_direction()/target_change() read context.posterior_weights. A regressor
  /// other than the exact GP computes them only for a rule that does (O(N M) for sparse-vfe).
  virtual bool uses_posterior_weights() const { return true; }
  /// Whether every correction adds a point, certain or not (the aggregation baseline).
  virtual bool always_adds_points() const { return false; }
  /// ILoSA's rules change the targets by a rank-one matrix dY = w εᵀ. Such a rule writes w (N)
  /// and returns true, which lets the GP update α with one matrix-vector product instead of a
  /// matrix product; a rule of another form returns false and only target_change() is used.
  virtual bool target_direction(const CorrectionContext& /*context*/,
                                Eigen::Ref<Eigen::VectorXd> /*w*/) const {
    return false;
  }
  /// For a rank-one rule whose K⁻¹w the context already determines (w a multiple of k*, whose
  /// (K + σn² I)⁻¹k* is the posterior weights): writes K⁻¹w (N) and returns true, so that the GP
  /// update costs O(N P) instead of a matrix-vector product. Called only with a regressor that
  /// has point weights (gp::Regressor::has_point_weights(): its posterior weights are
  /// (K + σn² I)⁻¹k*, the exact GP).
  virtual bool solved_direction(const CorrectionContext& /*context*/,
                                Eigen::Ref<Eigen::VectorXd> /*K_inverse_w*/) const {
    return false;
  }
  /// The target change dY (N × P) for the output correction ε (P) at x. Allocates nothing.
  virtual void target_change(const CorrectionContext& context,
                             const Eigen::Ref<const Eigen::VectorXd>& epsilon,
                             Eigen::Ref<Eigen::MatrixXd> dY) const = 0;
};

using UpdateRuleRegistry = Registry<std::unique_ptr<UpdateRule>(const UpdateRuleOptions&)>;
/// The update rules by name ("pseudo-inverse", "kernel-scaled", "aggregate", and any added by a
/// user's code with add()).
UpdateRuleRegistry& update_rule_registry();

/// An unknown name is an InvalidInput error listing the known ones.
std::unique_ptr<UpdateRule> make_update_rule(const std::string& name,
                                             const UpdateRuleOptions& options = {});
std::vector<std::string> update_rule_names();

}  // namespace ilosa::learners
