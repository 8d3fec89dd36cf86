// Category heat maps: each cell has its value's colour on the shared scale, cells without a
// value are light grey, bad sizes are rejected by name, the bytes depend on the input alone.
#include <cmath>
#include <limits>
#include <map>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/category_heat_map.hpp"

namespace ilosa::viz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

CategoryHeatMap two_by_two() {
  Eigen::MatrixXd values(2, 2);
  values << 0.0, 1.0, kNaN, 0.5;
  return {"kernel x rule", "rule", "kernel", {"pinv", "scaled"}, {"rbf", "wendland"}, values, {}};
}

int count(const Image& image, Rgb color) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.at(x, y) == color;
  return n;
}

TEST(VizCategoryHeatMap, CellsTakeTheirValuesColourAndMissingCellsAreGrey) {
  CategoryHeatMapOptions options;
  options.title = "success";
  options.colorbar_label = "success_rate";
  const Image image = render_category_heat_maps({two_by_two()}, options);
  EXPECT_EQ(image.width, options.panel_width_px + 110);
  // A cell fills about a quarter of the grid (~140 × 110 px, less the value's text).
  const int cell = 5000;
  EXPECT_GT(count(image, options.scale.color(0.0)), cell);
  EXPECT_GT(count(image, options.scale.color(1.0)), cell);
  EXPECT_GT(count(image, options.scale.color(0.5)), cell);
  EXPECT_GT(count(image, colors::kLightGrey), cell);
  // With the missing cell given a value instead, the grey block is gone.
  CategoryHeatMap full = two_by_two();
  full.values(1, 0) = 0.25;
  EXPECT_LT(count(render_category_heat_maps({full}, options), colors::kLightGrey), 100);
  // Deterministic.
  EXPECT_EQ(render_category_heat_maps({two_by_two()}, options).rgb, image.rgb);
}

TEST(VizCategoryHeatMap, PanelsAreLaidOutInRowsOfCols) {
  CategoryHeatMapOptions options;
  options.cols = 2;
  const Image image =
      render_category_heat_maps({two_by_two(), two_by_two(), two_by_two()}, options);
  EXPECT_EQ(image.width, 2 * options.panel_width_px + 110);
  EXPECT_EQ(image.height, 8 + 2 * options.panel_height_px);
}

TEST(VizCategoryHeatMap, BadInputIsRejectedByName) {
  CategoryHeatMapOptions options;
  CategoryHeatMap wrong = two_by_two();
  wrong.rows.push_back("rq");
  try {
    render_category_heat_maps({wrong}, options);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'kernel x rule'): values are 2 x 2, the labels 3 x 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(render_category_heat_maps({}, options), InvalidInput);
  options.scale.min = 1;
  options.scale.max = 1;
  EXPECT_THROW(render_category_heat_maps({two_by_two()}, options), InvalidInput);
}

}  // namespace
}  // namespace ilosa::viz
