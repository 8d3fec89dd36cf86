#pragma once
// Every parameter of the ILoSA learner (docs/reference/ilosa-algorithm.md §9), in SI units, with
// the defaults of this project and the `reference` preset that reproduces the authors' public code.
//
// Differences of the defaults from the public code (docs/learners.md lists them with reasons):
//  * force_split "symmetric": the public code spreads only a positive total force (§8);
//  * stiffness_target_max = K_max − K_mean: the public code clips the stiffness GP's targets to
//    [K_min, K_max] although its predictions are clipped to [0, K_max − K_mean];
//  * goal labelling is on (the public code's control step ignores the goal button).
#include <string>

#include <Eigen/Core>

#include "common/registry.hpp"

namespace ilosa::learners {

struct LearnerConfig {
  // --- stiffness (N/m) ---
  /// K_min: lowest translational stiffness sent to the controller.
  /// Range: ≥ 0, and min ≤ mean ≤ max.
  double min_stiffness_n_per_m = 0;
  /// K_max: highest translational stiffness sent to the controller.
  /// Range: ≥ 0.
  double max_stiffness_n_per_m = 2000;
  /// K_mean: the stiffness with no learned increment; the stiffness GP predicts ΔK over it.
  /// Range: ≥ 0.
  double mean_stiffness_n_per_m = 600;
  /// Limits of the predicted increment ΔK (per axis) before K = K_mean + ΔK is formed.
  /// Range: finite, min ≤ max.
  double min_stiffness_increment_n_per_m = 0;
  double max_stiffness_increment_n_per_m = 1400;
  /// Limits the stiffness GP's *targets* are clipped to after an update (§6).
  /// Range: finite, min ≤ 0 ≤ max (the demonstration's targets are 0).
  double min_stiffness_target_n_per_m = 0;
  double max_stiffness_target_n_per_m = 1400;
  /// Rotational stiffness (Nm/rad), scaled by the Eq. 7 factor like K.
  /// Range: ≥ 0.
  double rotational_stiffness_nm_per_rad = 30;
  /// Null-space stiffness (Nm/rad) when the null-space GP is certain.
  /// Range: ≥ 0.
  double nullspace_stiffness_nm_per_rad = 5;

  // --- attractor ---
  /// Δ_lim: attractor distance limit per axis (m); also the scale of the teleoperation input.
  /// Range: > 0.
  double attractor_distance_limit_m = 0.04;
  /// s, the authors' resample(step): the attractor target of a demonstration sample is the
  /// displacement s samples ahead (at 10 Hz, s/10 s); a larger s commands a faster motion.
  /// Range: ≥ 1.
  int resampling_step = 2;
  /// Largest orientation step per command, as a fraction of π/2 (saturated slerp, §4).
  /// Range: (0, 2].
  double max_orientation_step_fraction = 0.1;

  // --- uncertainty ---
  /// θ: a correction adds a point where (Σ − σn²)/(Σ_max − σn²) > θ, else edits targets (§6).
  /// Range: (0, 1).
  double add_point_threshold = 0.4;
  /// θ_K: above Σ/Σ_max > θ_K the stiffness is scaled by (1 − Σ/Σ_max)/(1 − θ_K) (Eq. 7).
  /// Range: (0, 1).
  double stiffness_modulation_threshold = 0.99;
  /// The same threshold for the null-space stiffness and the null-space GP's variance
  /// (the public code uses 0: the null-space stiffness always follows its GP's variance).
  /// Range: [0, 1).
  double nullspace_modulation_threshold = 0;

  // --- feedback ---
  /// Teleoperation inputs u ∈ [−1, 1]³ count as feedback only if some |u_i| exceeds this.
  /// Range: [0, 1).
  double feedback_dead_band = 0.05;
  /// Eq. 5 treats K as above K_mean only beyond this margin (N/m). The incremental target
  /// updates leave round-off of ~1e-13 N/m in ΔK where the targets are back at 0; without the
  /// margin that round-off alone would flip the interpretation (the public code refits exactly).
  /// Range: ≥ 0.
  double stiffness_comparison_tolerance_n_per_m = 1e-6;
  /// Whether the goal button labels the current position (zero Δx, ΔK at its maximum).
  bool goal_labelling = true;
  /// Database update rule: a name of update_rule_registry() ("pseudo-inverse", "kernel-scaled",
  /// "aggregate", update_rule.hpp).
  std::string update_rule = "kernel-scaled";
  /// The public code's clip of the pseudo-inverse A⁺ to [−1, 1] (pseudo-inverse rule only).
  bool clip_pseudo_inverse = false;

  // --- stabiliser and impedance ---
  /// Stabiliser: a name of stabilizer_registry() ("variance-gradient" (Eq. 6), "none").
  std::string stabilizer = "variance-gradient";
  /// F_max (N): α is chosen so that |f_stable| stays below it at the shifted samples (§7).
  /// Range: > 0.
  double max_stabilizing_force_n = 20;
  /// A name of force_split_registry() (impedance_shaping.hpp): "symmetric" (|f| is spread,
  /// default) or "one-sided" (the public code: only f > KΔ_lim).
  std::string force_split = "symmetric";

  // --- GPs and training ---
  /// Kernel spec or preset of the attractor GP (the stiffness GP reuses its trained kernel);
  /// parsed when the config is validated (kernels/kernel_registry.hpp).
  std::string attractor_kernel = "ilosa";
  /// Kernel spec or preset of the null-space GP; parsed when the config is validated.
  std::string nullspace_kernel = "ilosa-nullspace";
  /// The regressor of the policy and null-space GPs, a name of gp::regressor_registry():
  /// "exact", "sparse-vfe", "sparse-fitc" or "compact" (which needs a compactly supported
  /// attractor and null-space kernel, e.g. a wendland leaf).
  std::string regressor = "exact";
  /// M, the inducing inputs of sparse-vfe and sparse-fitc (capped at the database size);
  /// ignored by the others.
  /// Range: ≥ 1.
  int inducing = 256;
  /// How sparse-vfe and sparse-fitc choose them: "subsample" (evenly along the demonstrations)
  /// or "greedy-variance" (gp::inducing_selection_names(), gp/sparse_inducing.hpp).
  std::string inducing_selection = "subsample";
  /// Diagonal jitter added to every GP's kernel matrix (scikit-learn's alpha).
  /// Range: > 0.
  double gp_jitter = 1e-10;
  /// Hyper-parameter optimiser: a name of hyperopt::optimizer_registry(), or kNoOptimizer
  /// ("none") to keep the kernel spec's values.
  std::string optimizer = "nlopt-lbfgs";
  /// Random restarts of the optimiser (the public code: 20; range ≥ 0), and their seed.
  int optimizer_restarts = 20;
  unsigned optimizer_seed = 0;

  // --- rates ---
  /// Demonstration recording rate and control rate (Hz); the latter converts feedback steps
  /// into feedback time. Range: > 0.
  double recording_rate_hz = 10;
  double control_rate_hz = 100;

  /// Throws InvalidInput naming the first field that breaks its rule and its value.
  void validate() const;
};

using LearnerPresetRegistry = Registry<LearnerConfig()>;
/// The named presets: "default" (LearnerConfig{}) and "reference" (the authors' public code).
LearnerPresetRegistry& learner_preset_registry();
LearnerConfig learner_preset(const std::string& name);
std::string learner_preset_names();

/// The `optimizer` value that keeps the kernel spec's hyper-parameters.
inline constexpr const char* kNoOptimizer = "none";
/// Throws InvalidInput naming `field` unless `name` is kNoOptimizer or a registered optimiser.
void require_optimizer_name(const std::string& name, const char* field);

}  // namespace ilosa::learners
