// submit_sweep_to_slurm: the files under DIR/slurm and the two sbatch calls (slurm_batch.hpp).
#include <array>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/slurm_batch.hpp"

namespace ilosa::experiments {
namespace fs = std::filesystem;
namespace {

std::string run_with_popen(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("slurm: could not run '" + command + "'");
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) output += buffer.data();
  const int status = pclose(pipe.release());
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw std::runtime_error("slurm: '" + command + "' failed (exit " + std::to_string(code) +
                             (code == 127 ? "; is Slurm's sbatch on PATH?" : "") + "): " + output);
  }
  return output;
}

// `sbatch --parsable` prints "<job id>[;<cluster>]".
std::string job_id_of(const std::string& output, const std::string& command) {
  const std::string line = output.substr(0, output.find_first_of(";\n"));
  const bool ok = !line.empty() && line.find_first_not_of("0123456789") == std::string::npos;
  if (!ok)
    throw std::runtime_error("slurm: no job id in the output of '" + command + "': " + output);
  return line;
}

// A resumed submission must not race the previous one: the previous array must have left the
// queue (else its shards would run twice); a merge still queued then waits on a dependency that
// can no longer hold (where the site overrides --kill-on-invalid-dep), so it is cancelled.
void settle_previous_submission(const nlohmann::json& last,
                                const std::function<std::string(const std::string&)>& run,
                                std::ostream& out) {
  const std::string array_job = last.value("array_job", "");
  // %F: the array job id of an array task, the job id of any other job.
  const std::string queued = "\n" + run("squeue -h -o %F") + "\n";
  const auto in_queue = [&](const std::string& id) {
    return !id.empty() && queued.find("\n" + id + "\n") != std::string::npos;
  };
  require(!in_queue(array_job), "--resume: array job ", array_job,
          " of the previous submission is still queued or running; wait for it (squeue) or "
          "scancel it first");
  for (const char* key : {"merge_job", "fallback_merge_job"}) {
    const std::string merge_job = last.value(key, "");
    if (!in_queue(merge_job)) continue;
    run("scancel " + merge_job);
    out << "cancelled merge job " << merge_job
        << " of the previous submission (its array has ended, so it would never start)\n";
  }
}

// The two merges of an array: `afterok` when every task ended by itself (the array script exits
// 0 also for a failed shard), `afternotok` when a task was killed. Exactly one of the two
// dependencies can hold; Slurm cancels the other job (--kill-on-invalid-dep=yes) rather than
// leave it pending for ever.
std::string merge_command(const std::string& dependency, const std::string& array_job,
                          const std::string& script) {
  return "sbatch --parsable --kill-on-invalid-dep=yes --dependency=" + dependency + ":" +
         array_job + " " + shell_word(script) + " " + dependency;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace

SlurmSubmission submit_sweep_to_slurm(const ExperimentDefinition& experiment,
                                      const SlurmOptions& options, std::ostream& out) {
  validate_slurm_options(options);
  const fs::path dir = fs::absolute(options.out_dir).lexically_normal();
  const fs::path slurm_dir = dir / "slurm";
  const fs::path record_path = slurm_dir / "submission.json";
  const auto runs = plan_runs(experiment);
  require(!runs.empty(), "slurm: ", experiment.source, " plans no runs (every point skipped?)");

  nlohmann::json record;
  if (fs::exists(record_path))
    record = nlohmann::json::parse(read_file(record_path), nullptr, false);
  const bool submitted_before =
      record.is_object() && !record.value("submissions", nlohmann::json::array()).empty();

  SlurmSubmission submission;
  if (options.resume) {
    require(record.is_object() && record.contains("array_size"), "--resume: '",
            record_path.string(), "' does not exist; nothing was submitted to this --out yet");
    require(record.at("document") == experiment.document, "--resume: ", options.config,
            " (quick: ", options.quick ? "yes" : "no", ") is not the config submitted to '",
            dir.string(), "' (", (slurm_dir / "config.yaml").string(), ")");
    submission.array_size = record.at("array_size").get<int>();
    require(options.array_size == 0 || options.array_size == submission.array_size,
            "--array-size: ", options.array_size, " differs from the first submission's ",
            submission.array_size, " (shards must keep their runs)");
    if (submitted_before && !options.dry_run)
      settle_previous_submission(record.at("submissions").back(),
                                 options.run_command ? options.run_command : run_with_popen, out);
    submission.shards = missing_shards(experiment, dir.string(), submission.array_size);
  } else {
    require(!submitted_before, "slurm: '", dir.string(), "' already has a submission (",
            record_path.string(), "); use --resume to submit its missing shards, or another --out");
    const int wanted = options.array_size > 0 ? options.array_size : kDefaultArraySize;
    submission.array_size = std::min<int>(wanted, static_cast<int>(runs.size()));
    for (int i = 0; i < submission.array_size; ++i) submission.shards.push_back(i);
    record = {{"format", "ilosa-slurm-submission"},
              {"version", 1},
              {"experiment", experiment.name},
              {"source", options.config},
              {"quick", options.quick},
              {"array_size", submission.array_size},
              {"runs", runs.size()},
              {"document", experiment.document},
              {"submissions", nlohmann::json::array()}};
  }
  if (submission.shards.empty()) {
    out << "every run of " << experiment.name << " has its metrics.json; nothing to submit\n";
    return submission;
  }

  fs::create_directories(slurm_dir / "logs");
  if (!options.resume)
    write_file_atomically((slurm_dir / "config.yaml").string(), read_file(options.config));
  submission.array_script = (slurm_dir / "array.sbatch").string();
  submission.merge_script = (slurm_dir / "merge.sbatch").string();
  write_file_atomically(
      submission.array_script,
      array_script(experiment, options, submission.array_size, submission.shards));
  write_file_atomically(submission.merge_script, merge_script(experiment, options));

  const std::string array_command = "sbatch --parsable " + shell_word(submission.array_script);
  submission.commands.push_back(array_command);
  const std::string shards_text = array_index_list(submission.shards);
  out << experiment.name << ": " << runs.size() << " runs in " << submission.array_size
      << " shards; " << (options.resume ? "missing shards " : "shards ") << shards_text << "\n";
  if (options.dry_run) {
    for (const char* dependency : {"afterok", "afternotok"})
      submission.commands.push_back(
          merge_command(dependency, "<array job id>", submission.merge_script));
    out << "dry run: wrote " << submission.array_script << " and " << submission.merge_script
        << "; would run:\n";
    for (const auto& c : submission.commands) out << "  " << c << "\n";
  } else {
    const auto run = options.run_command ? options.run_command : run_with_popen;
    submission.array_job_id = job_id_of(run(array_command), array_command);
    const auto submit_merge = [&](const char* dependency) {
      const std::string command =
          merge_command(dependency, submission.array_job_id, submission.merge_script);
      submission.commands.push_back(command);
      return job_id_of(run(command), command);
    };
    submission.merge_job_id = submit_merge("afterok");
    submission.fallback_merge_job_id = submit_merge("afternotok");
    out << "submitted array job " << submission.array_job_id << " (tasks " << shards_text
        << ") and merge job " << submission.merge_job_id << " (afterok:" << submission.array_job_id
        << "); if a task is killed (time limit, node failure), merge job "
        << submission.fallback_merge_job_id << " (afternotok:" << submission.array_job_id
        << ") runs instead\n"
        << "scripts and logs: " << slurm_dir.string() << "; results: " << dir.string() << "\n";
    record["submissions"].push_back({{"time", utc_now()},
                                     {"array_job", submission.array_job_id},
                                     {"merge_job", submission.merge_job_id},
                                     {"fallback_merge_job", submission.fallback_merge_job_id},
                                     {"shards", submission.shards}});
  }
  write_file_atomically(record_path.string(), record.dump(2) + "\n");
  return submission;
}

}  // namespace ilosa::experiments
