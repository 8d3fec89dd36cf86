#pragma once
// Runs an experiment (or a shard of it) into a result directory, on local threads, and writes
// the summary: the library entry point behind `ilosa run` and `ilosa sweep`, for in-process use
// (the paper report):
//
//   auto experiment = read_experiment("experiments/A-unplug.yaml", /*quick=*/true);
//   RunnerOptions options;
//   options.out_dir = "out/A";
//   ExperimentResult result = run_experiment(experiment, options);
//   result.summary.groups.at("one-demo").metrics.at("goal_error_m").mean;
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"

namespace ilosa::experiments {

struct RunnerOptions {
  std::string out_dir = "out/experiment";
  /// Only runs with this seed (`ilosa run --seed N`); the seed need not be in the config.
  std::optional<std::uint64_t> seed;
  /// Only this slice of the plan (`--shard I/N`).
  Shard shard;
  /// Local worker threads (each run is single-threaded).
  int jobs = 1;
  /// Progress lines (per run and per phase) go here; null for none.
  std::ostream* progress = nullptr;
  /// Skip runs whose metrics.json already exists (resume an interrupted sweep).
  bool resume = false;
};

struct ExperimentResult {
  std::string name;
  std::string out_dir;
  std::vector<RunRecord> runs;  ///< the runs executed now, in plan order
  Summary summary;              ///< of everything in out_dir after these runs
  int failed = 0;               ///< runs that threw (their record says why)
};

/// The runs `options` selects from the plan (seed filter, then shard).
std::vector<PlannedRun> select_runs(const ExperimentDefinition& experiment,
                                    const RunnerOptions& options);

/// Runs the selected runs, writes their directories, experiment.json and summary.json.
ExperimentResult run_experiment(const ExperimentDefinition& experiment,
                                const RunnerOptions& options);

}  // namespace ilosa::experiments
