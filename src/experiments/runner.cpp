#include "experiments/runner.hpp"

#include <atomic>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "experiments/episode.hpp"

namespace ilosa::experiments {
namespace fs = std::filesystem;

std::vector<PlannedRun> select_runs(const ExperimentDefinition& experiment,
                                    const RunnerOptions& options) {
  std::vector<PlannedRun> all = plan_runs(experiment);
  if (options.seed) {
    // A seed from the command line replaces the config's list; ids and indices follow it.
    ExperimentDefinition one = experiment;
    one.seeds = {*options.seed};
    all = plan_runs(one);
  }
  return select_shard(all, options.shard);
}

ExperimentResult run_experiment(const ExperimentDefinition& experiment,
                                const RunnerOptions& options) {
  require(options.jobs >= 1 && options.jobs <= 256, "--jobs must be in [1, 256], got ",
          options.jobs);
  const std::vector<PlannedRun> runs = select_runs(experiment, options);
  fs::create_directories(options.out_dir);
  ExperimentDefinition recorded = experiment;
  if (options.seed) recorded.seeds = {*options.seed};
  const auto manifest_path = (fs::path(options.out_dir) / "experiment.json").string();
  const auto manifest = experiment_manifest(recorded, plan_runs(recorded));
  if (fs::exists(manifest_path)) {
    // Shards of one sweep may share a directory; other experiments may not.
    const auto existing = nlohmann::json::parse(read_file(manifest_path), nullptr, false);
    require(!existing.is_discarded() &&
                existing.value("document", nlohmann::json()) == manifest["document"],
            "run: '", options.out_dir,
            "' holds results of another experiment or mode; choose "
            "another --out");
  } else {
    write_file_atomically(manifest_path, manifest.dump(2) + "\n");
  }

  std::mutex mutex;
  auto say = [&](const std::string& line) {
    if (options.progress == nullptr) return;
    std::lock_guard<std::mutex> lock(mutex);
    *options.progress << line << std::endl;
  };
  std::vector<RunRecord> records(runs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> finished{0}, failed{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      const PlannedRun& run = runs[i];
      const std::string dir = (fs::path(options.out_dir) / run.id()).string();
      if (options.resume && fs::exists(dir + "/metrics.json")) {
        records[i] = read_run_record(dir + "/metrics.json");
        ++finished;
        continue;
      }
      try {
        EpisodeOutput out = run_episode(run, say);
        write_episode(out, dir);
        records[i] = out.record;
      } catch (const std::exception& e) {
        // Bad input of one run (or a broken simulation) fails that run, not the sweep.
        RunRecord r;
        r.id = run.id();
        r.group = run.group;
        r.variant = run.variant;
        r.sweep_point = run.sweep_point;
        r.seed = run.seed;
        r.config = run.config.to_json();
        r.ok = false;
        r.error = e.what();
        fs::create_directories(dir);
        write_run_record(dir + "/metrics.json", r);
        records[i] = r;
        ++failed;
      }
      const int done = ++finished;
      std::ostringstream line;
      line << "[" << done << "/" << runs.size() << "] " << run.id() << ": ";
      const auto& r = records[i];
      if (!r.ok) {
        line << "FAILED: " << r.error;
      } else {
        line << std::setprecision(3) << "success " << r.metrics.at("success_rate")
             << ", goal error " << r.metrics.at("goal_error_m") << " m, " << r.wall_s << " s";
      }
      say(line.str());
    }
  };
  const int threads =
      std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(1, runs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();

  ExperimentResult result;
  result.name = experiment.name;
  result.out_dir = options.out_dir;
  result.runs = std::move(records);
  result.failed = failed;
  result.summary = write_summary(options.out_dir);
  return result;
}

}  // namespace ilosa::experiments
