// ilosa lasa: the LASA handwriting benchmark (docs/lasa.md). Learns a GP dynamical system
// (position → velocity) from a shape's demonstrations, rolls it out from each demonstration's
// start and measures the reproductions.
//
//   ilosa lasa --data data/lasa/Angle.csv --out out/lasa/Angle [--config lasa.yaml]
//   ilosa lasa --all data/lasa --out out/lasa [--config lasa.yaml]
//
// --data writes DIR/reproductions.csv (demo,t,x,y in the file's unit) and DIR/metrics.json (keys
// dtw_mm, sea_mm2, vrms_mm_per_s, end_error_mm, fit_seconds, rollout_seconds, demos, convergence;
// extend, never rename). --all writes DIR/<shape>/ for every *.csv of FOLDER (sorted) and
// DIR/summary.md, DIR/summary.csv. One line per shape on stdout. Bad input → exit code 2.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "common/errors.hpp"
#include "ilosa/command_registry.hpp"
#include "ilosa/output_paths.hpp"
#include "lasa/lasa_config.hpp"
#include "lasa/shape_run.hpp"

namespace ilosa::app {
namespace {

struct LasaArguments {
  std::string data, all, out, config;
};

lasa::SummaryRow run_one(const std::string& csv, const std::string& dir,
                         const lasa::LasaConfig& config) {
  const auto run = lasa::run_shape(csv, config);
  lasa::write_shape_outputs(run, dir);
  const auto row = lasa::summary_row(run);
  std::cout << run.shape.name << ": dtw_mm " << row.mean.dtw_mm << ", sea_mm2 " << row.mean.sea_mm2
            << ", vrms_mm_per_s " << row.mean.vrms_mm_per_s << ", end_error_mm "
            << row.mean.end_error_mm << ", fit_seconds " << row.fit_seconds;
  if (row.convergence_with_prior >= 0)
    std::cout << ", converged " << row.convergence_without_prior << " without / "
              << row.convergence_with_prior << " with prior";
  std::cout << std::endl;
  return row;
}

void run_lasa(const LasaArguments& args) {
  require(args.data.empty() != args.all.empty(),
          "lasa: give exactly one of --data SHAPE.csv or --all FOLDER");
  const lasa::LasaConfig config =
      args.config.empty() ? lasa::LasaConfig{} : lasa::read_lasa_config(args.config);
  // Before the (long) learning: an --out that cannot be created is refused at once.
  require_creatable_folder({"--out", args.out});
  if (!args.data.empty()) {
    run_one(args.data, args.out, config);
    return;
  }
  require(std::filesystem::is_directory(args.all), "lasa: --all '", args.all,
          "' is not a directory");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(args.all))
    if (entry.is_regular_file() && entry.path().extension() == ".csv")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  require(!files.empty(), "lasa: --all '", args.all, "' holds no .csv file");
  // Every shape is read before the first is learned, so that a bad file is refused before any
  // output is written (rather than after the shapes before it, with no summary).
  for (const auto& file : files) lasa::load_shape(file, config.unit_m);
  std::vector<lasa::SummaryRow> rows;
  for (const auto& file : files) {
    const std::string name = std::filesystem::path(file).stem().string();
    rows.push_back(run_one(file, args.out + "/" + name, config));
  }
  lasa::write_summary(rows, args.out);
}

void add_lasa(CLI::App& app) {
  auto args = std::make_shared<LasaArguments>();
  auto* cmd = app.add_subcommand("lasa", "LASA benchmark: learn, roll out and measure a shape");
  cmd->add_option("--data", args->data, "one shape's CSV (demo,t,x,y,vx,vy)");
  cmd->add_option("--all", args->all, "a folder: every *.csv in it, plus a summary table");
  cmd->add_option("--out", args->out, "output directory")->required();
  cmd->add_option("--config", args->config, "YAML recipe (docs/lasa.md)");
  cmd->callback([args] { run_lasa(*args); });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_lasa);

}  // namespace ilosa::app
