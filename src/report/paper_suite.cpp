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
      // Not the paper's: why C and D do not reproduce (docs/experiments.md).
      {"C-ls", "ablation-wipe-length-scale.yaml",
       "Ablation: the kernel's length-scale bound on wiping (why C fails)",
       "Training leaves the attractor kernel's length scales on their upper bound, so the bound "
       "sets how far a correction reaches: at 0.1 m (the paper configs' kernel, variant "
       "l-max-0.10) the whole 9 × 3.6 cm loop is within one length scale. The free variant of C "
       "with the bound at 0.1, 0.05 and 0.03 m, everything else as in C."},
      {"D-ls", "ablation-insert-length-scale.yaml",
       "Ablation: the kernel's length-scale bound on insertion (why D fails)",
       "The same on D's 15 users: at 0.1 m a correction at the face or in the hole reaches along "
       "the whole 10 cm descent to the 2 mm hole."},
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
    runner.resume = options.resume;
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
