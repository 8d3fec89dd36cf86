// `ilosa sweep CONFIG [--out DIR] [--shard I/N] [--jobs J] [--quick] [--resume]`: expands the
// config's variants, sweep lists and seeds into runs and executes them on J local threads; with
// --shard only the I-th of N slices (run k belongs to slice k mod N, 0 <= I < N), so that a job
// array (Slurm: --shard $SLURM_ARRAY_TASK_ID/N) covers the sweep; then `ilosa merge`.
// `--slurm [--partition P] [--array-size N] [--time HH:MM:SS] [--dry-run]` submits that job
// array, an afterok merge job and an afternotok one for killed tasks instead
// (experiments/slurm_batch.hpp, docs/cluster.md); with
// --slurm, --jobs is the CPUs of one array task (default 1) and --resume submits only the
// missing shards.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "experiments/command_line.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/slurm_batch.hpp"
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
  bool slurm = false;
  std::string partition;
  int array_size = 0;
  std::string time;
  bool dry_run = false;
};

void submit_to_slurm(const SweepArgs& args) {
  const auto experiment = experiments::read_experiment(args.config, args.quick);
  experiments::SlurmOptions o;
  o.config = args.config;
  o.out_dir = args.out.empty() ? "out/" + experiment.name : args.out;
  o.quick = args.quick;
  o.partition = args.partition;
  o.array_size = args.array_size;
  o.time = args.time;
  o.cpus_per_task = args.jobs > 0 ? args.jobs : 1;
  o.dry_run = args.dry_run;
  o.resume = args.resume;
  // The jobs run this very program (a cluster shares the file system with the login node).
  o.ilosa_program = std::filesystem::canonical("/proc/self/exe").string();
  experiments::submit_sweep_to_slurm(experiment, o, std::cout);
}

void add_sweep(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a config's sweep (variants x lists x seeds)");
  cmd->add_option("CONFIG", args->config, "experiment YAML")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "result directory (default out/<experiment name>)");
  cmd->add_option("--shard", args->shard, "I/N: run only the I-th of N slices (0 <= I < N)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "local worker threads (default: the cores)");
  cmd->add_flag("--quick", args->quick, "apply the config's quick patch (short runs)");
  cmd->add_flag("--resume", args->resume,
                "skip runs that already have metrics.json (--slurm: submit the missing shards)");
  cmd->add_flag("--slurm", args->slurm, "submit a Slurm job array over shards and a merge job");
  cmd->add_option("--partition", args->partition,
                  "--slurm: the partition (default: the cluster's)");
  cmd->add_option("--array-size", args->array_size, "--slurm: shards N (default min(runs, 32))")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--time", args->time, "--slurm: time limit of one array task, HH:MM:SS");
  cmd->add_flag("--dry-run", args->dry_run, "--slurm: write and print the scripts, do not submit");
  cmd->callback([args] {
    const bool slurm_only =
        !args->partition.empty() || args->array_size > 0 || !args->time.empty() || args->dry_run;
    if (slurm_only && !args->slurm)
      throw InvalidInput("--partition, --array-size, --time and --dry-run need --slurm");
    if (args->slurm) {
      if (args->shard != "0/1")
        throw InvalidInput("--shard: the array chooses the shards with --slurm, got '" +
                           args->shard + "'");
      submit_to_slurm(*args);
      return;
    }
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
