// `ilosa atlas [--config experiments/atlas.yaml] [--out DIR] [--quick] [--jobs J] [--resume]
// [--report-only]`: runs the ablation atlas (every task × kernel × update rule × stabiliser ×
// regressor × seed the config plans, minus its skip rules) on J local threads and writes
// DIR/atlas.md, a self-contained DIR/atlas.html, DIR/runs.csv and DIR/summary.json.
// --report-only runs nothing and reports what DIR holds (the Slurm merge job uses it).
// Exit code 1 if a run failed, 2 for bad input.
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "ilosa/command_registry.hpp"
#include "report/atlas_report.hpp"

namespace ilosa::app {
namespace {

void add_atlas(CLI::App& app) {
  auto options = std::make_shared<report::AtlasOptions>();
  options->jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto* cmd = app.add_subcommand("atlas", "Run the ablation atlas and write atlas.md/html");
  cmd->add_option("--config", options->config, "atlas config")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  cmd->add_option("--out", options->out_dir, "result and report directory (default out/<name>)");
  cmd->add_flag("--quick", options->quick, "the config's quick slice");
  cmd->add_option("--jobs", options->jobs, "local worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--resume", options->resume, "keep runs that already have metrics.json");
  cmd->add_flag("--report-only", options->report_only, "run nothing; report the results in --out");
  cmd->callback([options] {
    options->progress = &std::cerr;
    const report::AtlasResult result = report::run_atlas(*options);
    std::cout << "atlas:  " << result.markdown_path << "\n"
              << "html:   " << result.html_path << "\n"
              << "runs:   " << result.out_dir << "/runs.csv (" << result.analysis.runs_found
              << " of " << result.analysis.runs_expected << " runs, " << result.failed
              << " failed), " << result.seconds << " s\n";
    if (result.failed > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_atlas);

}  // namespace ilosa::app
