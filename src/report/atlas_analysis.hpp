#pragma once
// The numbers of the ablation atlas (`ilosa atlas`), computed from the run records of a result
// directory: per task (the config's variant), for every pair of sweep factors the mean of a
// metric over the runs of each level pair (the heat maps), the main effect of each factor (its
// levels' means with the spread over seeds), and every combination ranked best to worst with
// its run time.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "experiments/experiment_config.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"

namespace ilosa::report {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// A sweep axis of the config as a factor of the atlas.
struct AtlasFactor {
  std::string key;                     ///< the axis path as runs record it (sweep_point key)
  std::string name;                    ///< for people: the path's last component
  std::vector<std::string> levels;     ///< labels, in the config's order
  std::vector<nlohmann::json> values;  ///< what the runs' sweep_point holds for each level
};

/// One heat map: the mean of a metric over the ok runs of each (row level, column level).
struct AtlasPairMap {
  std::size_t row_factor = 0, col_factor = 0;  ///< indices into AtlasAnalysis::factors
  Eigen::MatrixXd mean;                        ///< NaN where no ok run has the metric
  Eigen::MatrixXi runs;                        ///< ok runs with the metric per cell
};

struct AtlasLevelEffect {
  std::string level;
  double mean = kNoValue;     ///< mean over seeds of the per-seed means
  double seed_sd = kNoValue;  ///< sample sd of the per-seed means (0 for one seed)
  int seeds = 0;
  int runs = 0;
};

struct AtlasMainEffect {
  std::size_t factor = 0;
  std::vector<AtlasLevelEffect> levels;
};

/// One combination (a group of the plan) of one task.
struct AtlasCombination {
  std::string group;
  std::vector<std::string> levels;  ///< per factor
  int runs = 0, failed = 0;
  double success_rate = kNoValue, goal_error_m = kNoValue;
  double wall_mean_s = kNoValue, wall_total_s = 0;
};

struct AtlasMetricView {
  std::string metric;
  std::vector<AtlasPairMap> pairs;  ///< every pair of factors with ≥ 2 levels
  std::vector<AtlasMainEffect> main_effects;
};

struct AtlasTask {
  std::string task;  ///< the variant
  std::vector<AtlasMetricView> metrics;
  std::vector<AtlasCombination> combinations;  ///< best first
  int runs = 0, failed = 0;
  double wall_total_s = 0;
};

struct AtlasAnalysis {
  std::string experiment;
  std::vector<AtlasFactor> factors;
  std::vector<std::string> heat_map_metrics;
  std::vector<AtlasTask> tasks;  ///< in the config's variant order
  std::vector<experiments::SkippedGroup> skipped;
  int runs_expected = 0, runs_found = 0, failed = 0;
  double wall_total_s = 0;
};

/// The `atlas.heat_maps` list of the config (default: success_rate, goal_error_m); InvalidInput
/// naming `atlas.…` for anything else than a list of metric names.
std::vector<std::string> atlas_heat_map_metrics(
    const experiments::ExperimentDefinition& experiment);

/// Ranks success rate (higher first), then goal error (lower first); missing values last.
bool better_combination(const AtlasCombination& a, const AtlasCombination& b);

AtlasAnalysis analyse_atlas(const experiments::ExperimentDefinition& experiment,
                            const std::vector<experiments::RunRecord>& records);

}  // namespace ilosa::report
