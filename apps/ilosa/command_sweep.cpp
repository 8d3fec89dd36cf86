// `ilosa sweep CONFIG [--out DIR] [--shard I/N] [--jobs J] [--quick] [--resume]`: expands the
// config's variants, sweep lists and seeds into runs and executes them on J local threads; with
// --shard only the I-th of N slices (run k belongs to slice k mod N, 0 <= I < N), so that a job
// array (Slurm: --shard $SLURM_ARRAY_TASK_ID/N) covers the sweep; then `ilosa merge`.
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "experiments/command_line.hpp"
#include "experiments/run_plan.hpp"
#include "ilosa/command_registry.hpp"

namespace ilosa::app {
namespace {

struct SweepArgs {
  std::string config;
  std::string out;
  std::string shard = "0/1";
  int jobs = 0;
  bool quick = false;
  bool resume = false;
};

void add_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a config's sweep (variants x lists x seeds)");
  cmd->add_option("CONFIG", args->config, "experiment YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "result directory (default out/<experiment name>)");
  cmd->add_option("--shard", args->shard, "I/N: run only the I-th of N slices (0 <= I < N)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "local worker threads (default: the cores)");
  cmd->add_flag("--quick", args->quick, "apply the config's quick patch (short runs)");
  cmd->add_flag("--resume", args->resume, "skip runs that already have metrics.json");
  cmd->callback([args] {
    experiments::ExperimentCommand c;
    c.config = args->config;
    c.out = args->out;
    c.quick = args->quick;
    c.resume = args->resume;
    c.shard = experiments::parse_shard(args->shard);
    c.jobs = args->jobs > 0 ? args->jobs
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const auto result = experiments::run_experiment_command(c, std::cout, std::cerr);
    if (result.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_sweep);

}  // namespace ilosa::app
