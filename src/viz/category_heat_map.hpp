#pragma once
// Heat maps over categories (the factor pairs of an ablation: kernel × update rule, …): a grid
// of panels, each a matrix of cells coloured by value through one shared ColorScale, with the
// value printed in the cell, the level names as row and column labels, and one colour bar.
// Cells without a value (NaN: a combination that was not run) are light grey and show "–".
//
//   CategoryHeatMap panel{"kernel × regressor", "regressor", "kernel", {"exact", "compact"},
//                         {"rbf", "wendland"}, values /* 2 × 2 */, {}};
//   save_png(render_category_heat_maps({panel}, options), "success.png");
#include <string>
#include <vector>

#include <Eigen/Core>

#include "viz/color.hpp"
#include "viz/figure.hpp"

namespace ilosa::viz {

struct CategoryHeatMap {
  std::string title;
  std::string x_label;  ///< the factor along the columns
  std::string y_label;  ///< the factor along the rows
  std::vector<std::string> columns;
  std::vector<std::string> rows;
  Eigen::MatrixXd values;  ///< rows × columns; NaN: no value
  /// Optional cell texts (rows × columns, row-major); empty: the value with `value_format`.
  std::vector<std::string> cell_text;
};

struct CategoryHeatMapOptions {
  std::string title;  ///< of the whole figure
  ColorScale scale;   ///< shared by every panel (min < max)
  std::string colorbar_label;
  const char* value_format = "%.2g";  ///< printf format of a cell's value
  int panel_width_px = 380;
  int panel_height_px = 300;
  int cols = 3;  ///< panels per row
  void validate() const;
};

/// The figure (deterministic pixels); InvalidInput naming the panel and field for sizes that
/// disagree, an empty level list or no panel.
Image render_category_heat_maps(const std::vector<CategoryHeatMap>& panels,
                                const CategoryHeatMapOptions& options);

}  // namespace ilosa::viz
