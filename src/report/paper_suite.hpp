#pragma once
// The paper's experiments A, A′, B, C and D run in simulation with their default configs
// (experiments/*.yaml), in process, one result directory each: the data of the report; then the
// two length-scale ablations that show why C and D do not reproduce.
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/runner.hpp"

namespace ilosa::report {

/// One experiment of the paper: its key in the report, its config and what the paper ran.
struct PaperExperimentSpec {
  std::string key;          ///< "A", "A2", "B", "C", "D"; "C-ls", "D-ls" for the ablations
  std::string config_file;  ///< relative to the experiments folder
  std::string title;        ///< "Table I: unplugging, 1 vs 3 demonstrations"
  std::string note = {};    ///< what the reader needs to read the table ("" for none)
};

/// A, A′, B, C, D in the paper's order, then the ablations C-ls and D-ls.
const std::vector<PaperExperimentSpec>& paper_experiments();

struct PaperSuiteOptions {
  std::string experiments_dir = "experiments";  ///< where the YAML configs are
  std::string out_dir = "out/paper";            ///< results go to out_dir/runs/<key>
  bool quick = false;                           ///< the configs' quick patches
  int jobs = 2;                                 ///< local worker threads per experiment
  /// Reuse the runs already complete under out_dir (their metrics.json), e.g. to rebuild the
  /// report after a change of the report alone.
  bool resume = false;
  std::ostream* progress = nullptr;  ///< progress lines; null for none
};

struct PaperExperimentResult {
  PaperExperimentSpec spec;
  std::string config_path;
  experiments::ExperimentDefinition definition;
  experiments::ExperimentResult result;
  double seconds = 0;  ///< wall-clock time of the experiment
};

struct PaperSuiteResult {
  std::vector<PaperExperimentResult> experiments;
  double seconds = 0;
};

/// Runs every experiment of paper_experiments(); InvalidInput if a config is missing or bad
/// (before anything runs: all configs are read first).
PaperSuiteResult run_paper_suite(const PaperSuiteOptions& options);

}  // namespace ilosa::report
