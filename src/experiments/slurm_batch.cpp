#include "experiments/slurm_batch.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "common/errors.hpp"
#include "experiments/run_plan.hpp"

namespace ilosa::experiments {
namespace fs = std::filesystem;
namespace {

std::string absolute_dir(const std::string& dir) {
  return fs::absolute(dir).lexically_normal().string();
}

std::string job_name(const ExperimentDefinition& experiment) {
  return "ilosa-" + label_of(experiment.name);
}

// The #SBATCH lines both scripts share.
std::string common_directives(const SlurmOptions& options) {
  std::string lines;
  if (!options.partition.empty()) lines += "#SBATCH --partition=" + options.partition + "\n";
  if (!options.time.empty()) lines += "#SBATCH --time=" + options.time + "\n";
  return lines;
}

}  // namespace

std::string shell_word(const std::string& word) {
  std::string out = "'";
  for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string array_index_list(const std::vector<int>& indices) {
  std::vector<int> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::string out;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(sorted[i]);
    if (j > i) out += "-" + std::to_string(sorted[j]);
    i = j + 1;
  }
  return out;
}

namespace {

bool all_digits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
  });
}

// Slurm's own formats: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS (no std::regex:
// GCC 12 warns inside it under the sanitizers).
bool is_slurm_time(std::string text) {
  const auto dash = text.find('-');
  if (dash != std::string::npos) {
    if (!all_digits(text.substr(0, dash))) return false;
    text = text.substr(dash + 1);
  }
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const auto colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  if (parts.size() > 3 || !all_digits(parts[0])) return false;
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (parts[i].size() != 2 || !all_digits(parts[i])) return false;
  return true;
}

bool is_partition_list(const std::string& text) {
  if (text.empty() || text.front() == ',' || text.back() == ',' ||
      text.find(",,") != std::string::npos)
    return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '.' || c == '-' ||
           c == ',';
  });
}

}  // namespace

void validate_slurm_options(const SlurmOptions& options) {
  require(options.time.empty() || is_slurm_time(options.time),
          "--time: must be HH:MM:SS (or D-HH:MM:SS, MM:SS, MM), got '", options.time, "'");
  require(options.partition.empty() || is_partition_list(options.partition),
          "--partition: must be a partition name (letters, digits, _ . -) or a comma-separated "
          "list, got '",
          options.partition, "'");
  require(options.array_size >= 0, "--array-size: must be >= 1, got ", options.array_size);
  require(options.cpus_per_task >= 1 && options.cpus_per_task <= 256,
          "--jobs: must be in [1, 256] (CPUs per array task), got ", options.cpus_per_task);
}

std::vector<int> missing_shards(const ExperimentDefinition& experiment, const std::string& out_dir,
                                int array_size) {
  require(array_size >= 1, "slurm: the array size must be >= 1, got ", array_size);
  std::vector<int> missing;
  const auto runs = plan_runs(experiment);
  for (const auto& run : runs) {
    const int shard = static_cast<int>(run.index % static_cast<std::size_t>(array_size));
    const fs::path shard_file =
        fs::path(out_dir) / "shards" / std::to_string(shard) / run.id() / "metrics.json";
    const fs::path merged_file = fs::path(out_dir) / run.id() / "metrics.json";
    if (!fs::exists(shard_file) && !fs::exists(merged_file)) missing.push_back(shard);
  }
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  return missing;
}

std::string array_script(const ExperimentDefinition& experiment, const SlurmOptions& options,
                         int array_size, const std::vector<int>& shards) {
  const std::string dir = absolute_dir(options.out_dir);
  const std::string outcome =
      shell_word(dir + "/slurm/outcomes") + "/shard-\"$SLURM_ARRAY_TASK_ID\"";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << experiment.name << ": task I of this job array runs shard I/" << array_size
    << " of the sweep into shards/I\n"
    << "# (written by `ilosa sweep --slurm`; a merge job waits for it with afterok, a second one\n"
    << "# with afternotok).\n"
    << "#SBATCH --job-name=" << job_name(experiment) << "\n"
    << "#SBATCH --array=" << array_index_list(shards) << "\n"
    << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n"
    << "#SBATCH --output=" << dir << "/slurm/logs/shard-%A_%a.out\n"
    << common_directives(options) << "set -u\n"
    << shell_word(options.ilosa_program) << " sweep " << shell_word(dir + "/slurm/config.yaml")
    << (options.quick ? " --quick" : "") << " --shard \"$SLURM_ARRAY_TASK_ID/" << array_size
    << "\" --out " << shell_word(dir + "/shards") << "/\"$SLURM_ARRAY_TASK_ID\" --jobs "
    << options.cpus_per_task << " --resume\n"
    << "status=$?\n"
    << "# The shard's outcome, whatever it was: 0 every run done, 1 some runs failed (they are\n"
    << "# results: their metrics.json say why, the summary counts them as failed), anything else\n"
    << "# the shard failed and its runs without metrics.json stay missing. The task still exits "
       "0,\n"
    << "# so that the afterok merge runs and its summary lists the missing runs; only a task\n"
    << "# killed from outside (time limit, node failure, out of memory) fails, and then the\n"
    << "# afternotok merge runs instead. `ilosa sweep --slurm --resume` resubmits the missing.\n"
    << "mkdir -p " << shell_word(dir + "/slurm/outcomes") << "\n"
    << "printf '{\"shard\": %s, \"array_job\": \"%s\", \"job\": \"%s\", \"host\": \"%s\", "
       "\"exit_status\": %s, \"ended\": \"%s\"}\\n' \\\n"
    << "  \"$SLURM_ARRAY_TASK_ID\" \"${SLURM_ARRAY_JOB_ID:-}\" \"${SLURM_JOB_ID:-}\" "
       "\"$(hostname)\" \"$status\" \\\n"
    << "  \"$(date -u +%Y-%m-%dT%H:%M:%SZ)\" >" << outcome << ".json.tmp\n"
    << "mv -f " << outcome << ".json.tmp " << outcome << ".json\n"
    << "if [ \"$status\" -gt 1 ]; then\n"
    << "  echo \"shard $SLURM_ARRAY_TASK_ID failed (exit $status); its runs are missing\" >&2\n"
    << "fi\n"
    << "exit 0\n";
  return s.str();
}

std::string merge_script(const ExperimentDefinition& experiment, const SlurmOptions& options) {
  const std::string dir = absolute_dir(options.out_dir);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << experiment.name << ": merges the shards into " << dir
    << " (summary.json, runs.csv).\n"
    << "# Submitted twice per array, the first argument says which: `afterok` runs once every\n"
    << "# task has ended by itself (a failed shard included: its runs are missing),\n"
    << "# `afternotok` once a task was killed (time limit, node failure); Slurm cancels the one\n"
    << "# whose dependency can no longer hold (--kill-on-invalid-dep=yes).\n"
    << "#SBATCH --job-name=" << job_name(experiment) << "-merge\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << dir << "/slurm/logs/merge-%j.out\n"
    << common_directives(options) << "set -eu\n"
    << "if [ \"${1:-afterok}\" = afternotok ]; then\n"
    << "  echo \"a task of the array was killed (time limit, node failure): merging the shards "
       "that wrote results\"\n"
    << "fi\n"
    << "# Only the shards that got as far as writing their experiment.json (a shard that failed\n"
    << "# at once has none, or no directory at all).\n"
    << "shards=()\n"
    << "for shard in " << shell_word(dir + "/shards") << "/*; do\n"
    << "  if [ -f \"$shard/experiment.json\" ]; then shards+=(\"$shard\"); fi\n"
    << "done\n"
    << "if [ \"${#shards[@]}\" -eq 0 ]; then\n"
    << "  echo \"no shard wrote results; see " << dir << "/slurm/logs\" >&2\n"
    << "  exit 1\n"
    << "fi\n"
    << shell_word(options.ilosa_program) << " merge \"${shards[@]}\" --out " << shell_word(dir)
    << "\n";
  if (experiment.document.contains("atlas"))
    s << shell_word(options.ilosa_program) << " atlas --config "
      << shell_word(dir + "/slurm/config.yaml") << (options.quick ? " --quick" : "") << " --out "
      << shell_word(dir) << " --report-only\n";
  s << "# The shards that failed (their outcome, as each array task recorded it).\n"
    << "for outcome in " << shell_word(dir + "/slurm/outcomes") << "/shard-*.json; do\n"
    << "  if [ -f \"$outcome\" ] && ! grep -q '\"exit_status\": [01],' \"$outcome\"; then\n"
    << "    echo \"failed shard: $(cat \"$outcome\")\"\n"
    << "  fi\n"
    << "done\n";
  return s.str();
}

}  // namespace ilosa::experiments
