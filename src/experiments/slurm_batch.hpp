#pragma once
// An experiment's sweep as Slurm jobs (`ilosa sweep CONFIG --slurm`, docs/cluster.md): a job
// array whose task I runs shard I/N into DIR/shards/I and records its outcome, and a merge job
// that depends on the whole array with `afterok` and merges the shards into DIR (and writes the
// atlas report when the config has an `atlas` section). A task exits 0 also when its shard
// failed (the merge's summary then lists the shard's runs as missing); for a task killed from
// outside (time limit, node failure) a second merge job depends on the array with `afternotok`.
// Slurm cancels whichever of the two can no longer start. Everything Slurm sees is under
// DIR/slurm/:
//
//   DIR/slurm/config.yaml       the config as submitted (the jobs read this copy)
//   DIR/slurm/array.sbatch      the job array (one task per shard)
//   DIR/slurm/merge.sbatch      the merge (dependency given on the sbatch command line)
//   DIR/slurm/submission.json   N, the config's document and every submission's job ids
//   DIR/slurm/outcomes/         shard-<I>.json: each task's exit status, host, job ids
//   DIR/slurm/logs/             shard-<A>_<I>.out, merge-<J>.out
//
// `resume` submits only the shards with a planned run that has no metrics.json yet (in its shard
// directory or in DIR), with the N of the first submission, and a new merge.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"

namespace ilosa::experiments {

struct SlurmOptions {
  std::string config;  ///< the experiment YAML as given (copied to DIR/slurm/config.yaml)
  std::string out_dir;
  bool quick = false;
  std::string partition;  ///< empty: the cluster's default partition
  int array_size = 0;     ///< shards N; 0: min(runs, kDefaultArraySize)
  std::string time;       ///< per array task, [D-]HH:MM:SS; empty: the partition's default
  int cpus_per_task = 1;  ///< also the sweep's --jobs inside a task
  bool dry_run = false;   ///< write and print, do not submit
  bool resume = false;
  std::string ilosa_program;  ///< absolute path of the `ilosa` the jobs run
  /// Runs one shell command line and returns its stdout; throws on a non-zero exit. The
  /// default runs it with popen (tests may substitute a recorder).
  std::function<std::string(const std::string&)> run_command;
};

inline constexpr int kDefaultArraySize = 32;

struct SlurmSubmission {
  int array_size = 0;       ///< N
  std::vector<int> shards;  ///< submitted now (all for a first submission)
  std::string array_script, merge_script;
  std::vector<std::string> commands;       ///< the sbatch command lines (run, or printed)
  std::string array_job_id, merge_job_id;  ///< empty for a dry run or nothing to submit
  std::string fallback_merge_job_id;       ///< the afternotok merge (runs if a task is killed)
};

/// `word` as one single-quoted shell word (each ' written as '\'').
std::string shell_word(const std::string& word);

/// "0-3,5,7-8": Slurm's --array list of sorted, distinct indices.
std::string array_index_list(const std::vector<int>& indices);

/// Checks --time ([D-]HH:MM:SS, or MM:SS / MM as Slurm reads them) and --partition (a name
/// or a comma-separated list); InvalidInput naming the option and the value.
void validate_slurm_options(const SlurmOptions& options);

/// The shards (of `array_size`) with a planned run that has no metrics.json under
/// `out_dir`/shards/<I> nor under `out_dir`.
std::vector<int> missing_shards(const ExperimentDefinition& experiment, const std::string& out_dir,
                                int array_size);

/// The batch scripts' text.
std::string array_script(const ExperimentDefinition& experiment, const SlurmOptions& options,
                         int array_size, const std::vector<int>& shards);
std::string merge_script(const ExperimentDefinition& experiment, const SlurmOptions& options);

/// Writes DIR/slurm/, submits (unless a dry run) and prints what it did to `out`.
SlurmSubmission submit_sweep_to_slurm(const ExperimentDefinition& experiment,
                                      const SlurmOptions& options, std::ostream& out);

}  // namespace ilosa::experiments
