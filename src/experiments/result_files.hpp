#pragma once
// The result directory of an experiment (docs/experiments.md, "Files"):
//
//   DIR/experiment.json               what was run: name, the document, quick, the planned run ids
//   DIR/<group>/seed-<N>/metrics.json one run: id, group, variant, sweep point, seed, the resolved
//                                     config, status ("ok" or "failed" with the error), metrics
//   DIR/<group>/seed-<N>/timeseries.csv, model.json
//   DIR/summary.json                  per group: mean and standard deviation of every metric
//   DIR/runs.csv                      one row per run: sweep keys, seed, status, every metric
//
// Every file is written atomically, so a reader (or `ilosa merge`) never sees half of one.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/metrics.hpp"
#include "experiments/run_plan.hpp"

namespace ilosa::experiments {

inline constexpr const char* kExperimentFormat = "ilosa-experiment";
inline constexpr const char* kRunFormat = "ilosa-run";
inline constexpr const char* kSummaryFormat = "ilosa-experiment-summary";
inline constexpr int kResultVersion = 1;

/// One run's record (the contents of metrics.json).
struct RunRecord {
  std::string id;
  std::string group;
  std::string variant;
  nlohmann::json sweep_point = nlohmann::json::object();
  std::uint64_t seed = 0;
  nlohmann::json config = nlohmann::json::object();
  bool ok = true;
  std::string error;  ///< why the run failed (ok == false)
  /// Why model.json could not be written (empty if it was); the run's metrics stand.
  std::string model_error;
  /// Metric name → value (numbers only; a metric that does not apply is absent).
  std::map<std::string, double> metrics;
  /// The roll-outs a reflex ended (experiments/reflex_record.hpp), a JSON list.
  nlohmann::json reflexes = nlohmann::json::array();
  /// Metrics that are text, in the same "metrics" object (e.g. policy_sha256); not summarised.
  std::map<std::string, std::string> text_metrics;
  double wall_s = 0;

  nlohmann::json to_json() const;
  /// Validates the format; errors name `source`.
  static RunRecord from_json(const nlohmann::json& document, const std::string& source);
};

void write_run_record(const std::string& path, const RunRecord& record);
RunRecord read_run_record(const std::string& path);

/// experiment.json: the definition and the planned run ids.
nlohmann::json experiment_manifest(const ExperimentDefinition& experiment,
                                   const std::vector<PlannedRun>& runs);

struct GroupSummary {
  std::string variant;
  nlohmann::json sweep_point = nlohmann::json::object();
  int runs = 0;    ///< runs found
  int failed = 0;  ///< … of which failed (their metrics are not aggregated)
  std::map<std::string, MeanStd> metrics;
  /// Evaluation roll-outs ended by a reflex, over the group's runs, and per limit.
  int reflexes = 0;
  std::map<std::string, int> reflex_limits;
};

struct Summary {
  std::string experiment;
  int runs_expected = 0;  ///< from experiment.json (0 if absent)
  int runs_found = 0;
  /// The planned runs (experiment.json) without a metrics.json, by id: a failed shard's runs.
  std::vector<std::string> missing_runs;
  std::map<std::string, GroupSummary> groups;  ///< keyed by group (variant [+ sweep point])

  nlohmann::json to_json() const;
  static Summary from_json(const nlohmann::json& document, const std::string& source);
};

/// Aggregates the ok runs found under `dir` (every <group>/seed-*/metrics.json) per group.
Summary summarize(const std::vector<RunRecord>& records, const std::string& experiment,
                  int runs_expected);
/// Reads every run record under `dir`, sorted by id.
std::vector<RunRecord> read_run_records(const std::string& dir);
/// Summarises `dir` and writes DIR/summary.json and DIR/runs.csv; returns the summary.
Summary write_summary(const std::string& dir);
Summary read_summary(const std::string& path);

/// Copies the runs of every directory in `inputs` into `out` (which may be one of them) and
/// writes out/experiment.json and out/summary.json. All inputs must come from the same
/// experiment document; a run present twice must have identical metrics, else it is an error.
Summary merge_results(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace ilosa::experiments
