#pragma once
// What `ilosa run` and `ilosa sweep` share: read the config, run, print the summary table.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "experiments/runner.hpp"

namespace ilosa::experiments {

struct ExperimentCommand {
  std::string config;
  std::string out;  ///< empty: out/<experiment name>
  bool quick = false;
  bool resume = false;
  int jobs = 1;
  std::optional<std::uint64_t> seed;
  Shard shard;
};

/// Runs the command (progress on `log`, the per-variant table on `out`) and returns the result;
/// the caller turns result.failed > 0 into its exit code.
ExperimentResult run_experiment_command(const ExperimentCommand& command, std::ostream& out,
                                        std::ostream& log);

/// The per-group table of the main metrics (mean ± std) of a summary.
void print_summary(const Summary& summary, std::ostream& out);

}  // namespace ilosa::experiments
