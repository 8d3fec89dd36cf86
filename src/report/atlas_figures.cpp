#include "report/atlas_figures.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "experiments/run_plan.hpp"
#include "viz/category_heat_map.hpp"

namespace ilosa::report {
namespace {

// Rates are shown on their whole range, so that maps of different tasks compare; other metrics
// from 0 (all here are non-negative) to their largest value in this task.
viz::ColorScale scale_of(const std::string& metric, const AtlasMetricView& view) {
  viz::ColorScale scale;
  scale.map = metric == "success_rate" ? viz::Colormap::kViridis : viz::Colormap::kMagma;
  if (metric == "success_rate" || metric == "data_efficiency") return scale;
  double top = 0;
  for (const auto& pair : view.pairs)
    for (Eigen::Index k = 0; k < pair.mean.size(); ++k)
      if (std::isfinite(pair.mean(k))) top = std::max(top, pair.mean(k));
  scale.min = std::min(0.0, top);
  scale.max = top > scale.min ? top : scale.min + 1e-3;
  return scale;
}

}  // namespace

std::vector<AtlasFigure> render_atlas_figures(const AtlasAnalysis& analysis,
                                              const std::string& report_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(report_dir) / "figures");
  std::vector<AtlasFigure> figures;
  for (const auto& task : analysis.tasks) {
    for (const auto& view : task.metrics) {
      AtlasFigure figure{task.task, view.metric, "", ""};
      if (view.pairs.empty()) {
        figure.caption = "fewer than two factors have two or more levels";
        figures.push_back(figure);
        continue;
      }
      std::vector<viz::CategoryHeatMap> panels;
      for (const auto& pair : view.pairs) {
        const auto& rows = analysis.factors[pair.row_factor];
        const auto& cols = analysis.factors[pair.col_factor];
        panels.push_back({rows.name + " x " + cols.name,
                          cols.name,
                          rows.name,
                          cols.levels,
                          rows.levels,
                          pair.mean,
                          {}});
      }
      viz::CategoryHeatMapOptions options;
      options.title = task.task + ": " + view.metric + " (mean over runs; grey: not run)";
      options.scale = scale_of(view.metric, view);
      options.colorbar_label = view.metric;
      options.value_format = view.metric == "success_rate" ? "%.2f" : "%.3g";
      options.cols = std::min<int>(3, static_cast<int>(panels.size()));
      figure.file = "figures/atlas-" + experiments::label_of(task.task) + "-" +
                    experiments::label_of(view.metric) + ".png";
      viz::save_png(viz::render_category_heat_maps(panels, options),
                    (fs::path(report_dir) / figure.file).string());
      figure.caption = task.task + ": " + view.metric +
                       " over every pair of factors (each cell: the mean over the runs of the "
                       "other factors and the seeds; grey cells were skipped by a rule or not run)";
      figures.push_back(figure);
    }
  }
  return figures;
}

}  // namespace ilosa::report
