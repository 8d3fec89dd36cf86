#include <cmath>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/color.hpp"
#include "viz/heat_map.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using testing::color_distance;

TEST(VizColor, ColormapsHitTheirKnots) {
  EXPECT_EQ(colormap_color(Colormap::kViridis, 0), (Rgb{68, 1, 84}));
  EXPECT_EQ(colormap_color(Colormap::kViridis, 0.5), (Rgb{33, 145, 140}));
  EXPECT_EQ(colormap_color(Colormap::kViridis, 1), (Rgb{253, 231, 37}));
  EXPECT_EQ(colormap_color(Colormap::kMagma, 1), (Rgb{252, 253, 191}));
  EXPECT_EQ(colormap_color(Colormap::kViridis, -3), colormap_color(Colormap::kViridis, 0));
  EXPECT_EQ(colormap_color(Colormap::kGreys, 2), colors::kBlack);
  EXPECT_THROW(colormap_color(Colormap::kViridis, std::nan("")), InvalidInput);
  EXPECT_EQ(colormap_from_string("magma"), Colormap::kMagma);
  EXPECT_THROW(colormap_from_string("jet"), InvalidInput);
}

TEST(VizColor, ScaleMapsValuesThroughItsRange) {
  const ColorScale s{2, 4, Colormap::kViridis};
  EXPECT_DOUBLE_EQ(s.normalized(3), 0.5);
  EXPECT_EQ(s.color(3), colormap_color(Colormap::kViridis, 0.5));
  EXPECT_EQ(s.color(100), colormap_color(Colormap::kViridis, 1));
  EXPECT_THROW((ColorScale{1, 1}.validate()), InvalidInput);
}

TEST(VizColor, ColorbarMapsKnownValuesToKnownColours) {
  Figure figure;
  Axes& ax = figure.axes();
  HeatMapOptions options;
  options.value_range = Range{0, 10};
  options.scale.map = Colormap::kMagma;
  draw_heat_map(
      ax, [](double x, double) { return 10 * x; }, {0, 1}, {0, 1}, options);
  const auto bar = ax.colorbar();
  ASSERT_TRUE(bar.has_value());
  EXPECT_EQ(bar->scale.min, 0);
  EXPECT_EQ(bar->scale.max, 10);
  const Image image = figure.render();
  const int column = bar->bar.x + bar->bar.width / 2;
  for (double value : {0.0, 1.25, 2.5, 5.0, 7.5, 10.0}) {
    const int row = static_cast<int>(std::floor(bar->row_of(value)));
    // Exact at the value's row (one row of the bar spans 10 / (height − 1) of value).
    EXPECT_LE(color_distance(image.at(column, row), bar->scale.color(value)), 2)
        << "value " << value << " at row " << row;
  }
  // Known colours: 5 of 0 … 10 is magma's middle knot, 10 its last.
  EXPECT_LE(color_distance(image.at(column, static_cast<int>(bar->row_of(5))), Rgb{181, 54, 122}),
            2);
  EXPECT_LE(color_distance(image.at(column, static_cast<int>(bar->row_of(10))), Rgb{252, 253, 191}),
            2);
  // High values at the top: the top row is the map's last colour, the bottom row its first.
  EXPECT_EQ(image.at(column, bar->bar.y), colormap_color(Colormap::kMagma, 1));
  EXPECT_EQ(image.at(column, bar->bar.y + bar->bar.height - 1),
            colormap_color(Colormap::kMagma, 0));
  // The heat map itself uses the same scale: a pixel at x = 0.75 shows 7.5.
  const Eigen::Vector2d p = ax.to_pixel(0.75, 0.5);
  EXPECT_LE(color_distance(image.at(static_cast<int>(p.x()), static_cast<int>(p.y())),
                           bar->scale.color(7.5)),
            6);
}

}  // namespace
}  // namespace ilosa::viz
