#pragma once
// `ilosa atlas`: runs an ablation config (experiments/atlas.yaml: tasks as variants, factors as
// sweep axes, skip rules) and writes DIR/atlas.md and a self-contained DIR/atlas.html: per task
// heat maps of the `atlas.heat_maps` metrics over every factor pair, each factor's main effect
// with its spread over seeds, the best and worst combinations, and every combination with its
// run time; beside them DIR/runs.csv and DIR/summary.json. Every number comes from the runs.
#include <iosfwd>
#include <string>
#include <vector>

#include "report/atlas_analysis.hpp"
#include "report/atlas_figures.hpp"
#include "report/report_document.hpp"

namespace ilosa::report {

struct AtlasOptions {
  std::string config = "experiments/atlas.yaml";
  std::string out_dir;  ///< empty: out/<experiment name>
  bool quick = false;
  int jobs = 1;
  bool resume = false;       ///< keep runs that already have metrics.json
  bool report_only = false;  ///< run nothing: report the results already in out_dir
  std::ostream* progress = nullptr;
};

struct AtlasResult {
  AtlasAnalysis analysis;
  std::vector<AtlasFigure> figures;
  std::string out_dir, markdown_path, html_path;
  double seconds = 0;      ///< this command, runs and report
  double run_seconds = 0;  ///< the runs' wall time in this command (0 with report_only)
  int failed = 0;          ///< failed runs among the results
};

/// The document of an analysed atlas (no file is written).
ReportDocument build_atlas_document(const AtlasAnalysis& analysis,
                                    const std::vector<AtlasFigure>& figures,
                                    const experiments::ExperimentDefinition& experiment,
                                    double run_seconds, int jobs);

/// Runs (unless report_only), analyses, draws and writes atlas.md / atlas.html atomically.
AtlasResult run_atlas(const AtlasOptions& options);

}  // namespace ilosa::report
