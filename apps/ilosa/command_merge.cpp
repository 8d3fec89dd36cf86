// `ilosa merge DIR... [--out OUT]`: combines result directories of one experiment (the shards of
// a sweep) into OUT (default: the first DIR) and writes OUT/summary.json. A run present in two
// directories must have the same metrics; directories of different experiments are an error.
#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "experiments/result_files.hpp"
#include "ilosa/command_registry.hpp"

namespace ilosa::app {
namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

void add_merge(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand("merge", "Merge result directories and write summary.json");
  cmd->add_option("DIR", args->dirs, "result directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "merged directory (default: the first DIR)");
  cmd->callback([args] {
    const std::string out = args->out.empty() ? args->dirs.front() : args->out;
    const auto summary = experiments::merge_results(args->dirs, out);
    std::cout << "merged " << summary.runs_found << " of " << summary.runs_expected << " runs of "
              << summary.experiment << " into " << out << "/summary.json\n";
    if (!summary.missing_runs.empty()) {
      // A lost shard's runs by name, so that a merge job's log says what is missing.
      std::cout << "missing " << summary.missing_runs.size() << " planned runs (summary.json: "
                << "missing_runs):";
      const std::size_t shown = std::min<std::size_t>(summary.missing_runs.size(), 10);
      for (std::size_t i = 0; i < shown; ++i) std::cout << " " << summary.missing_runs[i];
      std::cout << (shown < summary.missing_runs.size() ? " …" : "") << "\n";
    }
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_merge);

}  // namespace ilosa::app
