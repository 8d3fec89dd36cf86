// `ilosa run CONFIG [--seed N] [--out DIR] [--quick] [--jobs J]`: runs an experiment config's
// runs (every variant; the config's seeds, or only seed N) into DIR and writes DIR/summary.json
// (docs/experiments.md). Exit code 1 if a run failed, 2 for bad input.
#include <cstdint>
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
  std::uint64_t seed = 0;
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
  // Unsigned and checked, so that a negative seed is an error rather than "no seed given".
  auto* seed =
      cmd->add_option("--seed", args->seed, "run only this seed, >= 0 (replaces the config's list)")
          ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "result directory (default out/<experiment name>)");
  cmd->add_flag("--quick", args->quick, "apply the config's quick patch (short runs)");
  cmd->add_option("--jobs", args->jobs, "local worker threads")->capture_default_str();
  cmd->callback([args, seed] {
    experiments::ExperimentCommand c;
    c.config = args->config;
    c.out = args->out;
    c.quick = args->quick;
    c.jobs = args->jobs;
    if (seed->count() > 0) c.seed = args->seed;
    const auto result = experiments::run_experiment_command(c, std::cout, std::cerr);
    if (result.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_run);

}  // namespace ilosa::app
