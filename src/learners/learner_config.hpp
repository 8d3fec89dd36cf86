#pragma once
// Every parameter of the ILoSA learner (docs/ilosa-algorithm.md §9), in SI units, with the
// defaults of this project and the `reference` preset that reproduces the authors' public code.
//
// Differences of the defaults from the public code (docs/learners.md lists them with reasons):
//  * force_split "symmetric": the public code spreads only a positive total force (§8);
//  * stiffness_target_max = K_max − K_mean: the public code clips the stiffness GP's targets to
//    [K_min, K_max] although its predictions are clipped to [0, K_max − K_mean];
//  * goal labelling is on (the public code's control step ignores the goal button).
#include <string>

#include <Eigen/Core>

namespace ilosa::learners {

struct LearnerConfig {
  // --- stiffness (N/m) ---
  /// K_min: lowest translational stiffness sent to the controller.
  double min_stiffness_n_per_m = 0;
  /// K_max: highest translational stiffness sent to the controller.
  double max_stiffness_n_per_m = 2000;
  /// K_mean: the stiffness with no learned increment; the stiffness GP predicts ΔK over it.
  double mean_stiffness_n_per_m = 600;
  /// Limits of the predicted increment ΔK (per axis) before K = K_mean + ΔK is formed.
  double min_stiffness_increment_n_per_m = 0;
  double max_stiffness_increment_n_per_m = 1400;
  /// Limits the stiffness GP's *targets* are clipped to after an update (§6).
  double min_stiffness_target_n_per_m = 0;
  double max_stiffness_target_n_per_m = 1400;
  /// Rotational stiffness (Nm/rad), scaled by the Eq. 7 factor like K.
  double rotational_stiffness_nm_per_rad = 30;
  /// Null-space stiffness (Nm/rad) when the null-space GP is certain.
  double nullspace_stiffness_nm_per_rad = 5;

  // --- attractor ---
  /// Δ_lim: attractor distance limit per axis (m); also the scale of the teleoperation input.
  double attractor_distance_limit_m = 0.04;
  /// s, the authors' resample(step): the attractor target of a demonstration sample is the
  /// displacement s samples ahead (at 10 Hz, s/10 s); a larger s commands a faster motion.
  int resampling_step = 2;
  /// Largest orientation step per command, as a fraction of π/2 (saturated slerp, §4).
  double max_orientation_step_fraction = 0.1;

  // --- uncertainty ---
  /// θ: a correction adds a point where (Σ − σn²)/(Σ_max − σn²) > θ, else edits targets (§6).
  double add_point_threshold = 0.4;
  /// θ_K: above Σ/Σ_max > θ_K the stiffness is scaled by (1 − Σ/Σ_max)/(1 − θ_K) (Eq. 7).
  double stiffness_modulation_threshold = 0.99;
  /// The same threshold for the null-space stiffness and the null-space GP's variance
  /// (the public code uses 0: the null-space stiffness always follows its GP's variance).
  double nullspace_modulation_threshold = 0;

  // --- feedback ---
  /// Teleoperation inputs u ∈ [−1, 1]³ count as feedback only if some |u_i| exceeds this.
  double feedback_dead_band = 0.05;
  /// Eq. 5 treats K as above K_mean only beyond this margin (N/m). The incremental target
  /// updates leave round-off of ~1e-13 N/m in ΔK where the targets are back at 0; without the
  /// margin that round-off alone would flip the interpretation (the public code refits exactly).
  double stiffness_comparison_tolerance_n_per_m = 1e-6;
  /// Whether the goal button labels the current position (zero Δx, ΔK at its maximum).
  bool goal_labelling = true;
  /// Database update rule by name: "pseudo-inverse", "kernel-scaled" or "aggregate".
  std::string update_rule = "kernel-scaled";
  /// The public code's clip of the pseudo-inverse A⁺ to [−1, 1] (pseudo-inverse rule only).
  bool clip_pseudo_inverse = false;

  // --- stabiliser and impedance ---
  /// Stabiliser by name: "variance-gradient" (Eq. 6) or "none".
  std::string stabilizer = "variance-gradient";
  /// F_max (N): α is chosen so that |f_stable| stays below it at the shifted samples (§7).
  double max_stabilizing_force_n = 20;
  /// "symmetric" (|f| is spread, default) or "one-sided" (the public code: only f > KΔ_lim).
  std::string force_split = "symmetric";

  // --- GPs and training ---
  /// Kernel spec or preset of the attractor GP (the stiffness GP reuses its trained kernel).
  std::string attractor_kernel = "ilosa";
  /// Kernel spec or preset of the null-space GP.
  std::string nullspace_kernel = "ilosa-nullspace";
  /// The regressor of the policy and null-space GPs by name (gp/regressor_registry.hpp):
  /// "exact", "sparse-vfe", "sparse-fitc" or "compact" (which needs a compactly supported
  /// attractor and null-space kernel, e.g. a wendland leaf).
  std::string regressor = "exact";
  /// M, the inducing inputs of sparse-vfe and sparse-fitc (capped at the database size);
  /// ignored by the others.
  int inducing = 256;
  /// How sparse-vfe and sparse-fitc choose them: "subsample" (evenly along the demonstrations)
  /// or "greedy-variance" (gp/sparse_inducing.hpp).
  std::string inducing_selection = "subsample";
  /// Diagonal jitter added to every GP's kernel matrix (scikit-learn's alpha).
  double gp_jitter = 1e-10;
  /// Hyper-parameter optimiser backend by name, or "none" to keep the kernel spec's values.
  std::string optimizer = "nlopt-lbfgs";
  /// Random restarts of the optimiser (the public code: 20), and their seed.
  int optimizer_restarts = 20;
  unsigned optimizer_seed = 0;

  // --- rates ---
  /// Demonstration recording rate and control rate (Hz); the latter converts feedback steps
  /// into feedback time.
  double recording_rate_hz = 10;
  double control_rate_hz = 100;

  /// Throws InvalidInput naming the first field that breaks its rule and its value.
  void validate() const;
};

/// The named presets: "default" (LearnerConfig{}) and "reference" (the authors' public code).
LearnerConfig learner_preset(const std::string& name);
std::string learner_preset_names();

}  // namespace ilosa::learners
