#include "report/paper_suite.hpp"

#include <chrono>
#include <filesystem>
#include <ostream>

#include "common/errors.hpp"

namespace ilosa::report {

const std::vector<PaperExperimentSpec>& paper_experiments() {
  static const std::vector<PaperExperimentSpec> specs = {
      {"A", "A-unplug.yaml", "Table I: unplugging, one vs three demonstrations"},
      {"A2", "A2-unplug-disturbance.yaml",
       "Table II: unplugging under random pushes, stabilising prior on vs off"},
      {"B", "B-push-box.yaml", "Table III: pushing a box, and losing contact with it"},
      {"C", "C-wipe-board.yaml", "Table IV: wiping a board, and adapting to an obstacle"},
      {"D", "D-insert-plug.yaml", "Table V: inserting a plug, 15 simulated users"},
  };
  return specs;
}

PaperSuiteResult run_paper_suite(const PaperSuiteOptions& options) {
  require(options.jobs >= 1 && options.jobs <= 64, "jobs: needs 1 … 64, got ", options.jobs);
  namespace fs = std::filesystem;
  PaperSuiteResult suite;
  // Read and validate every config before the first (long) run starts.
  for (const PaperExperimentSpec& spec : paper_experiments()) {
    PaperExperimentResult r;
    r.spec = spec;
    r.config_path = (fs::path(options.experiments_dir) / spec.config_file).string();
    require(fs::exists(r.config_path), "experiments folder '", options.experiments_dir, "' has no ",
            spec.config_file, " (the default config of experiment ", spec.key, ")");
    r.definition = experiments::read_experiment(r.config_path, options.quick);
    suite.experiments.push_back(std::move(r));
  }
  const auto start = std::chrono::steady_clock::now();
  for (PaperExperimentResult& r : suite.experiments) {
    if (options.progress) {
      *options.progress << "[paper] experiment " << r.spec.key << " (" << r.spec.config_file
                        << (options.quick ? ", quick" : "") << ")" << std::endl;
    }
    experiments::RunnerOptions runner;
    runner.out_dir = (fs::path(options.out_dir) / "runs" / r.spec.key).string();
    runner.jobs = options.jobs;
    runner.progress = options.progress;
    const auto t0 = std::chrono::steady_clock::now();
    r.result = experiments::run_experiment(r.definition, runner);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.progress) {
      *options.progress << "[paper] experiment " << r.spec.key << " done in " << r.seconds << " s ("
                        << r.result.runs.size() << " runs, " << r.result.failed << " failed)"
                        << std::endl;
    }
  }
  suite.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return suite;
}

}  // namespace ilosa::report
