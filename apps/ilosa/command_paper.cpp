// `ilosa paper [--out DIR] [--quick] [--jobs J] [--experiments FOLDER] [--resume]`: the project's
// main job. Runs the default experiments A, A′, B, C, D (experiments/*.yaml) in simulation and
// writes DIR/report.md and a self-contained DIR/report.html (tables beside the paper's numbers, the
// findings checked, the figures, configurations, seeds, library versions, run time), with the
// runs under DIR/runs/. Progress goes to stderr. Exit code 1 if a run failed, 2 for bad input.
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "ilosa/command_registry.hpp"
#include "report/paper_report.hpp"

namespace ilosa::app {
namespace {

struct PaperArgs {
  std::string out = "out/paper";
  std::string experiments = "experiments";
  bool quick = false;
  bool resume = false;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
};

void add_paper(CLI::App& app) {
  auto args = std::make_shared<PaperArgs>();
  auto* cmd = app.add_subcommand(
      "paper", "Run the paper's experiments in simulation and write the report (the main job)");
  cmd->add_option("--out", args->out, "report directory")->capture_default_str();
  cmd->add_flag("--quick", args->quick, "the configs' quick patches (about a minute)");
  cmd->add_flag("--resume", args->resume,
                "reuse the complete runs under --out (rebuild the report only where they exist)");
  cmd->add_option("--jobs", args->jobs, "local worker threads")->capture_default_str();
  cmd->add_option("--experiments", args->experiments, "folder of the experiment configs")
      ->capture_default_str();
  cmd->callback([args] {
    report::PaperReportOptions options;
    options.suite.out_dir = args->out;
    options.suite.experiments_dir = args->experiments;
    options.suite.quick = args->quick;
    options.suite.jobs = args->jobs;
    options.suite.resume = args->resume;
    options.suite.progress = &std::cerr;
    const report::PaperReportResult result = report::write_paper_report(options);
    int failed = 0, drawn = 0;
    for (const auto& e : result.suite.experiments) failed += e.result.failed;
    for (const auto& f : result.figures) drawn += !f.file.empty();
    std::cout << "report: " << result.markdown_path << "\n"
              << "html:   " << result.html_path << "\n"
              << "experiments: " << result.suite.experiments.size() << ", failed runs: " << failed
              << ", figures: " << drawn << " of " << result.figures.size() << ", " << result.seconds
              << " s\n";
    if (failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_paper);

}  // namespace ilosa::app
