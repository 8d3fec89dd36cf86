#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/heat_map.hpp"
#include "viz/markers.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using testing::color_distance;
using ::testing::HasSubstr;

TEST(VizHeatMap, FurrowIsDarkAlongTheDataAndBrightAway) {
  Figure figure;
  Axes& ax = figure.axes();
  // A variance furrow along y = 0.3 (low variance near the data).
  const auto variance = [](double, double y) { return 1 - std::exp(-50 * (y - 0.3) * (y - 0.3)); };
  HeatMapOptions options;
  options.scale.map = Colormap::kMagma;
  draw_heat_map(ax, variance, {0, 1}, {0, 1}, options);
  Eigen::MatrixXd data(3, 2);
  data << 0.2, 0.3, 0.5, 0.3, 0.8, 0.3;
  draw_points(ax, data, {MarkerShape::kFilledCircle, Rgb{0, 255, 0}, 4, 1, "training data"});
  const Image image = figure.render();
  const auto pixel = [&](double x, double y) {
    const Eigen::Vector2d p = ax.to_pixel(x, y);
    return image.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  const auto bar = ax.colorbar();
  ASSERT_TRUE(bar.has_value());
  EXPECT_LE(color_distance(pixel(0.35, 0.3), bar->scale.color(0)), 3);
  EXPECT_LE(color_distance(pixel(0.35, 0.9), bar->scale.color(variance(0, 0.9))), 6);
  EXPECT_EQ(pixel(0.5, 0.3), (Rgb{0, 255, 0}));  // the training point is on top
}

TEST(VizHeatMap, NanOrEmptyInputIsAnErrorNamingTheField) {
  Figure figure;
  try {
    draw_heat_map(figure.axes(), [](double x, double) { return x > 0.9 ? std::nan("") : x; },
                  {0, 1}, {0, 1});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("scalar field"));
    EXPECT_THAT(e.what(), HasSubstr("not finite"));
  }
  EXPECT_THROW(draw_heat_map(figure.axes(), GridScalarField{}), InvalidInput);
  GridScalarField g;
  g.x = Eigen::Vector2d(0, 1);
  g.y = Eigen::Vector3d(0, 1, 2);
  g.values = Eigen::Matrix2d::Zero();  // needs 3 × 2
  try {
    draw_heat_map(figure.axes(), g);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("heat map.values"));
  }
  HeatMapOptions bad;
  bad.value_range = Range{1, 0};
  EXPECT_THROW(draw_heat_map(
                   figure.axes(), [](double, double) { return 0.0; }, {0, 1}, {0, 1}, bad),
               InvalidInput);
  try {
    draw_points(figure.axes(), Eigen::MatrixXd(0, 2), {}, "training points");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("training points"));
  }
}

TEST(VizHeatMap, ConstantFieldStillGetsAColourBar) {
  Figure figure;
  draw_heat_map(figure.axes(), [](double, double) { return 2.0; }, {0, 1}, {0, 1});
  const auto bar = figure.axes().colorbar();
  ASSERT_TRUE(bar.has_value());
  EXPECT_LT(bar->scale.min, 2.0);
  EXPECT_GT(bar->scale.max, 2.0);
  EXPECT_NO_THROW(figure.render());
}

}  // namespace
}  // namespace ilosa::viz
