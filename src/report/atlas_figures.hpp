#pragma once
// The heat maps of the atlas: per task and metric one PNG with a panel per factor pair
// (viz/category_heat_map.hpp), written under DIR/figures/.
#include <string>
#include <vector>

#include "report/atlas_analysis.hpp"

namespace ilosa::report {

struct AtlasFigure {
  std::string task;
  std::string metric;
  std::string file;     ///< relative to the report directory; empty if not drawn
  std::string caption;  ///< or why it was not drawn
};

/// Renders every heat map of `analysis` into report_dir/figures/atlas-<task>-<metric>.png.
std::vector<AtlasFigure> render_atlas_figures(const AtlasAnalysis& analysis,
                                              const std::string& report_dir);

}  // namespace ilosa::report
