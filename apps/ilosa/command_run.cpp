// `ilosa run CONFIG [--seed N] [--out DIR] [--quick] [--jobs J]`: runs an experiment config's
// runs (every variant; the config's seeds, or only seed N) into DIR and writes DIR/summary.json
// (docs/experiments.md). Exit code 1 if a run failed, 2 for bad input.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "experiments/command_line.hpp"
#include "ilosa/command_registry.hpp"

namespace ilosa::app {
namespace {

struct RunArgs {
  std::string config;
  long long seed = -1;
  std::string out;
  bool quick = false;
  int jobs = 1;
};

void add_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run one experiment config (every variant, its seeds)");
  cmd->add_option("CONFIG", args->config, "experiment YAML (experiments/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--seed", args->seed, "run only this seed (replaces the config's list)");
  cmd->add_option("--out", args->out, "result directory (default out/<experiment name>)");
  cmd->add_flag("--quick", args->quick, "apply the config's quick patch (short runs)");
  cmd->add_option("--jobs", args->jobs, "local worker threads")->capture_default_str();
  cmd->callback([args] {
    require(args->seed >= -1, "--seed must be >= 0, got ", args->seed);
    experiments::ExperimentCommand c;
    c.config = args->config;
    c.out = args->out;
    c.quick = args->quick;
    c.jobs = args->jobs;
    if (args->seed >= 0) c.seed = static_cast<std::uint64_t>(args->seed);
    const auto result = experiments::run_experiment_command(c, std::cout, std::cerr);
    if (result.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_run);

}  // namespace ilosa::app
