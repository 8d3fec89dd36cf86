#pragma once
// The recipe of a LASA run (docs/lasa.md): how the GP dynamical system is learned, which field is
// rolled out, and the convergence map. A YAML file (`ilosa lasa --config`) overrides fields by
// name; an unknown key or a value of the wrong type is an InvalidInput error naming the key.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace ilosa::lasa {

/// Upper limits of the LASA config's counts, checked by validate(): far beyond the recipe's
/// values (grid 10, 20 restarts, 256 inducing inputs), and low enough that a slip cannot ask
/// for hours of roll-outs (the grid's starts grow with its square) or memory that is not there.
inline constexpr int kMaxConvergenceGrid = 200;
inline constexpr long kMaxInducing = 20000;
inline constexpr int kMaxRestarts = 1000;
inline constexpr int kMaxThreads = 256;
inline constexpr int kMaxEvaluations = 100000;

struct LasaConfig {
  // --- data ---
  /// Metres per length unit of the CSV (LASA: mm). Results are written back in that unit.
  double unit_m = 1e-3;  ///< > 0
  /// Training samples: first_sample, first_sample + every, … of each demonstration
  /// (the authors' notebook: every 10th from the 100th).
  int first_sample = 100;  ///< ≥ 0
  int every = 10;          ///< ≥ 1

  // --- learning ---
  /// Kernel spec or preset (docs/kernels.md); scikit-learn's start (1) and bounds (1e-5, 1e5).
  /// Parsed when the config is validated.
  std::string kernel = "const*matern32(ard)+white";
  /// A name of gp::regressor_registry() ("exact", "sparse-vfe", …).
  std::string regressor = "exact";
  /// Inducing inputs of "sparse-vfe".
  long inducing = 256;  ///< [1, kMaxInducing]
  /// A name of hyperopt::optimizer_registry(): "nlopt-lbfgs", "ceres-lbfgs", …
  std::string optimizer = "nlopt-lbfgs";
  /// Random restarts besides the kernel's initial θ, and their seed.
  int restarts = 20;  ///< [0, kMaxRestarts]
  std::uint64_t seed = 0;
  /// Threads running the restarts (0: one per core); θ does not depend on it.
  int threads = 0;  ///< [0, kMaxThreads]
  /// Diagonal jitter of the factorisations.
  double jitter = 1e-10;  ///< ≥ 0
  /// Per-start stopping rules (hyperopt/optimizer_options.hpp), scikit-learn's: its L-BFGS-B
  /// (scipy's defaults) stops at a relative decrease of 2.2e-9 (factr 1e7) or a projected
  /// gradient of 1e-5, on the same log-parameters. (The project's defaults, 1e-10 and 1e-8, reach
  /// the same optimum on the development shapes with 2-16 % more evaluations; docs/lasa.md.)
  double optimizer_function_tolerance = 2.2e-9;
  double optimizer_gradient_tolerance = 1e-5;
  int optimizer_max_evaluations = 500;  ///< [1, kMaxEvaluations]; the tolerances ≥ 0

  // --- the field that is rolled out ---
  /// A name of learners::stabilizer_registry(): "variance-gradient" adds ILoSA's stabilising
  /// prior −α∇Σ(x) (Eq. 6), "none" does not.
  std::string stabilizer = "none";
  /// α = min_j v_max / |∇Σ(ξ_j + ℓ)| over the training inputs ξ_j shifted by one length scale
  /// per axis (the learner's recipe, with a speed in place of the force limit), in m/s.
  double stabilizer_max_speed_m_per_s = 0.01;  ///< > 0
  /// Uncertainty modulation (Eq. 7 applied to the learned velocity): μ(x) is scaled by
  /// (1 − r)/(1 − θ) where r = Σ(x)/Σ_max > θ; off when false.
  bool uncertainty_modulation = false;
  double modulation_threshold = 0.5;  ///< [0, 1)

  // --- roll-outs ---
  /// Each roll-out runs for duration_factor × its demonstration's duration at the
  /// demonstration's time step, and stops within goal_tolerance_m of the goal (the origin).
  double duration_factor = 1.5;    ///< > 0
  double goal_tolerance_m = 5e-4;  ///< > 0

  // --- convergence map ---
  /// A convergence_grid × convergence_grid grid of starts over the demonstrations' bounding box
  /// widened by convergence_margin of its size on each side; each start runs for
  /// duration_factor × the longest demonstration at the median time step. 0 disables the map.
  int convergence_grid = 10;        ///< 0 (off) or [2, kMaxConvergenceGrid]
  double convergence_margin = 0.1;  ///< ≥ 0

  // --- output ---
  /// Write DIR/field.png and DIR/convergence.png (figures.hpp).
  bool figures = true;

  void validate() const;
};

/// Every field, by name.
nlohmann::ordered_json config_to_json(const LasaConfig& config);

/// Reads a YAML (or JSON) mapping of field names to values from `path` over `base`, validated.
LasaConfig read_lasa_config(const std::string& path, LasaConfig base = {});
/// The same from YAML (or JSON) text; errors name `source` where they would name the file.
LasaConfig parse_lasa_config(const std::string& text, const std::string& source,
                             LasaConfig base = {});

}  // namespace ilosa::lasa
