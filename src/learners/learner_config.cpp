#include "learners/learner_config.hpp"

#include <cmath>

#include <algorithm>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/registry.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "hyperopt/registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/config_field_error.hpp"
#include "learners/impedance_shaping.hpp"
#include "learners/stabilizer.hpp"
#include "learners/update_rule.hpp"

namespace ilosa::learners {
namespace {

void require_finite(double value, const char* field) {
  require_field(std::isfinite(value), field, "must be finite, got ", value);
}

void require_non_negative(double value, const char* field) {
  require_finite(value, field);
  require_field(value >= 0, field, "must be >= 0, got ", value);
}

void require_positive(double value, const char* field) {
  require_finite(value, field);
  require_field(value > 0, field, "must be > 0, got ", value);
}

void require_open_unit(double value, const char* field) {
  require_finite(value, field);
  require_field(value > 0 && value < 1, field, "must be in (0, 1), got ", value);
}

void require_one_of(const std::string& value, const std::vector<std::string>& names,
                    const char* field) {
  require_field(std::find(names.begin(), names.end(), value) != names.end(), field,
                "must be one of ", join_names(names), ", got '", value, "'");
}

// A spec is checked by parsing it: the names in it, its arguments and its limits.
void require_kernel_spec(const std::string& spec, const char* field) {
  require_field(!spec.empty(), field, "must not be empty");
  try {
    kernels::make_kernel(spec);
  } catch (const InvalidInput& e) {
    throw InvalidField(field, detail::concat("is not a kernel spec: ", e.what()));
  }
}

}  // namespace

void require_optimizer_name(const std::string& name, const char* field) {
  auto names = hyperopt::optimizer_names();
  names.insert(names.begin(), kNoOptimizer);
  require_one_of(name, names, field);
}

void LearnerConfig::validate() const {
  require_non_negative(min_stiffness_n_per_m, "min_stiffness_n_per_m");
  require_non_negative(max_stiffness_n_per_m, "max_stiffness_n_per_m");
  require_non_negative(mean_stiffness_n_per_m, "mean_stiffness_n_per_m");
  require(min_stiffness_n_per_m <= mean_stiffness_n_per_m &&
              mean_stiffness_n_per_m <= max_stiffness_n_per_m,
          "learner config: need min_stiffness_n_per_m <= mean_stiffness_n_per_m <= "
          "max_stiffness_n_per_m, got ",
          min_stiffness_n_per_m, ", ", mean_stiffness_n_per_m, ", ", max_stiffness_n_per_m);
  require_finite(min_stiffness_increment_n_per_m, "min_stiffness_increment_n_per_m");
  require_finite(max_stiffness_increment_n_per_m, "max_stiffness_increment_n_per_m");
  require_field(min_stiffness_increment_n_per_m <= max_stiffness_increment_n_per_m,
                "min_stiffness_increment_n_per_m", "(", min_stiffness_increment_n_per_m,
                ") must be <= max_stiffness_increment_n_per_m (", max_stiffness_increment_n_per_m,
                ")");
  require_finite(min_stiffness_target_n_per_m, "min_stiffness_target_n_per_m");
  require_finite(max_stiffness_target_n_per_m, "max_stiffness_target_n_per_m");
  require(min_stiffness_target_n_per_m <= 0 && 0 <= max_stiffness_target_n_per_m,
          "learner config: the stiffness target range [min_stiffness_target_n_per_m, "
          "max_stiffness_target_n_per_m] must contain 0 (the demonstration's targets), got [",
          min_stiffness_target_n_per_m, ", ", max_stiffness_target_n_per_m, "]");
  require_non_negative(rotational_stiffness_nm_per_rad, "rotational_stiffness_nm_per_rad");
  require_non_negative(nullspace_stiffness_nm_per_rad, "nullspace_stiffness_nm_per_rad");
  require_positive(attractor_distance_limit_m, "attractor_distance_limit_m");
  require_field(resampling_step >= 1, "resampling_step", "must be >= 1, got ", resampling_step);
  require_finite(max_orientation_step_fraction, "max_orientation_step_fraction");
  require_field(max_orientation_step_fraction > 0 && max_orientation_step_fraction <= 2,
                "max_orientation_step_fraction", "must be in (0, 2], got ",
                max_orientation_step_fraction);
  require_open_unit(add_point_threshold, "add_point_threshold");
  require_open_unit(stiffness_modulation_threshold, "stiffness_modulation_threshold");
  require_finite(nullspace_modulation_threshold, "nullspace_modulation_threshold");
  require_field(nullspace_modulation_threshold >= 0 && nullspace_modulation_threshold < 1,
                "nullspace_modulation_threshold", "must be in [0, 1), got ",
                nullspace_modulation_threshold);
  require_finite(feedback_dead_band, "feedback_dead_band");
  require_field(feedback_dead_band >= 0 && feedback_dead_band < 1, "feedback_dead_band",
                "must be in [0, 1), got ", feedback_dead_band);
  require_non_negative(stiffness_comparison_tolerance_n_per_m,
                       "stiffness_comparison_tolerance_n_per_m");
  require_one_of(update_rule, update_rule_names(), "update_rule");
  require_one_of(stabilizer, stabilizer_names(), "stabilizer");
  require_positive(max_stabilizing_force_n, "max_stabilizing_force_n");
  require_one_of(force_split, force_split_names(), "force_split");
  require_kernel_spec(attractor_kernel, "attractor_kernel");
  require_kernel_spec(nullspace_kernel, "nullspace_kernel");
  require_one_of(regressor, gp::regressor_names(), "regressor");
  require_field(inducing >= 1, "inducing", "must be >= 1, got ", inducing);
  require_one_of(inducing_selection, gp::inducing_selection_names(), "inducing_selection");
  require_positive(gp_jitter, "gp_jitter");
  require_optimizer_name(optimizer, "optimizer");
  require_field(optimizer_restarts >= 0, "optimizer_restarts", "must be >= 0, got ",
                optimizer_restarts);
  require_positive(recording_rate_hz, "recording_rate_hz");
  require_positive(control_rate_hz, "control_rate_hz");
}

LearnerPresetRegistry& learner_preset_registry() {
  static LearnerPresetRegistry registry("learner preset", [](LearnerPresetRegistry& r) {
    r.add("default", "this project's defaults (LearnerConfig{})", [] { return LearnerConfig{}; });
    r.add("reference", "the authors' public code (ILoSA.py) number for number", [] {
      LearnerConfig config;
      config.update_rule = "kernel-scaled";
      config.clip_pseudo_inverse = true;
      config.force_split = "one-sided";
      config.min_stiffness_target_n_per_m = config.min_stiffness_n_per_m;
      config.max_stiffness_target_n_per_m = config.max_stiffness_n_per_m;
      config.goal_labelling = false;
      return config;
    });
  });
  return registry;
}

LearnerConfig learner_preset(const std::string& name) {
  return learner_preset_registry().make(name);
}

std::string learner_preset_names() { return join_names(learner_preset_registry().names()); }

}  // namespace ilosa::learners
