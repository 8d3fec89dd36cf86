#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/vector_field.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using ::testing::HasSubstr;

// Coloured pixels near the arrow at `center` (pixels) along the unit pixel direction `dir`
// that lie 3…5 px off its axis (only the head is that wide), ahead of and behind the centre.
struct HeadCount {
  int ahead = 0, behind = 0;
};
HeadCount head_pixels(const Image& image, const Eigen::Vector2d& center, const Eigen::Vector2d& dir,
                      double half_length) {
  HeadCount count;
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const int r = static_cast<int>(half_length) + 3;
  for (int y = static_cast<int>(center.y()) - r; y <= static_cast<int>(center.y()) + r; ++y) {
    for (int x = static_cast<int>(center.x()) - r; x <= static_cast<int>(center.x()) + r; ++x) {
      const Eigen::Vector2d d = Eigen::Vector2d(x + 0.5, y + 0.5) - center;
      const double along = d.dot(dir), off = std::abs(d.dot(normal));
      if (off < 3 || off > 5 || std::abs(along) > half_length + 1) continue;
      if (!testing::not_white(image.at(x, y))) continue;
      (along > 0 ? count.ahead : count.behind) += 1;
    }
  }
  return count;
}

TEST(VizVectorField, ArrowsTowardsAKnownPointHaveTheirHeadsOnThatSide) {
  Figure figure;
  Axes& ax = figure.axes();
  const Eigen::Vector2d goal(0.5, 0.5);
  VectorFieldOptions options;
  options.arrows_x = options.arrows_y = 5;  // nodes at 0.1, 0.3, 0.5, 0.7, 0.9
  options.line_width_px = 3;
  draw_vector_field(
      ax, [&](double x, double y) { return Eigen::Vector2d(goal - Eigen::Vector2d(x, y)); }, {0, 1},
      {0, 1}, options);
  const Image image = figure.render();
  const double cell_px = std::min(0.2 * ax.x_scale(), 0.2 * ax.y_scale());
  // Magnitude 0.4 of the largest 0.4·√2: the arrow is 0.9 · cell / √2 long.
  const double half = 0.5 * 0.9 * cell_px / std::sqrt(2.0);
  struct Case {
    double x, y;
    Eigen::Vector2d pixel_dir;  // towards the goal, in image coordinates (y down)
  };
  for (const Case& c : {Case{0.1, 0.5, {1, 0}}, Case{0.9, 0.5, {-1, 0}}, Case{0.5, 0.1, {0, -1}},
                        Case{0.5, 0.9, {0, 1}}}) {
    const HeadCount n = head_pixels(image, ax.to_pixel(c.x, c.y), c.pixel_dir, half);
    EXPECT_GT(n.ahead, 5) << "no arrow head towards the goal at (" << c.x << ", " << c.y << ")";
    EXPECT_EQ(n.behind, 0) << "an arrow head away from the goal at (" << c.x << ", " << c.y << ")";
  }
}

TEST(VizVectorField, ColourAndColourBarFollowTheMagnitude) {
  Figure figure;
  Axes& ax = figure.axes();
  VectorFieldOptions options;
  options.arrows_x = options.arrows_y = 4;
  draw_vector_field(
      ax, [](double x, double) { return Eigen::Vector2d(3 * x, 0); }, {0, 1}, {0, 1}, options);
  const auto bar = ax.colorbar();
  ASSERT_TRUE(bar.has_value());
  EXPECT_DOUBLE_EQ(bar->scale.min, 0);
  EXPECT_DOUBLE_EQ(bar->scale.max, 3 * 0.875);  // the largest sampled magnitude
  EXPECT_EQ(bar->label, "|f| [N]");
  // The strongest arrow's shaft has the map's last colour.
  const Image image = figure.render();
  const Eigen::Vector2d c = ax.to_pixel(0.875, 0.375);
  EXPECT_LE(testing::color_distance(image.at(static_cast<int>(c.x()) - 8, static_cast<int>(c.y())),
                                    colormap_color(Colormap::kViridis, 1)),
            30);
}

TEST(VizVectorField, StreamlinesAreDrawnWhenAsked) {
  const auto render = [](bool streamlines) {
    Figure figure;
    VectorFieldOptions options;
    options.streamlines = streamlines;
    options.streamline_color = Rgb{255, 0, 255};
    draw_vector_field(
        figure.axes(), [](double x, double y) { return Eigen::Vector2d(-y, x); }, {-1, 1}, {-1, 1},
        options);
    const Image image = figure.render();
    return testing::count_pixels(image, 0, 0, image.width, image.height,
                                 [](Rgb p) { return p.r > 150 && p.g < 120 && p.b > 150; });
  };
  EXPECT_EQ(render(false), 0);
  EXPECT_GT(render(true), 500);
}

TEST(VizVectorField, NanOrEmptyInputIsAnErrorNamingTheField) {
  Figure figure;
  try {
    draw_vector_field(figure.axes(),
                      [](double x, double) {
                        return Eigen::Vector2d(
                            x > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0, 0);
                      },
                      {0, 1}, {0, 1});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("vector field"));
    EXPECT_THAT(e.what(), HasSubstr("not finite"));
  }
  EXPECT_THROW(draw_vector_field(figure.axes(), GridVectorField{}), InvalidInput);
  GridVectorField g;
  g.x = Eigen::Vector2d(0, 1);
  g.y = Eigen::Vector2d(0, 1);
  g.u = Eigen::Matrix2d::Zero();
  g.v = Eigen::Matrix2d::Zero();
  g.v(1, 0) = std::numeric_limits<double>::infinity();
  try {
    draw_vector_field(figure.axes(), g);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("vector field.v(1, 0)"));
  }
  g.v.setZero();
  g.x = Eigen::Vector2d(1, 0);
  EXPECT_THROW(draw_vector_field(figure.axes(), g), InvalidInput);
  try {
    draw_vector_field(figure.axes(), [](double, double) { return Eigen::Vector2d(1, 0); }, {0, 1},
                      {2, 2});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("y range"));
  }
  VectorFieldOptions bad;
  bad.arrows_x = 1;
  EXPECT_THROW(bad.validate(), InvalidInput);
}

TEST(VizVectorField, GridFieldInterpolatesBilinearly) {
  GridVectorField g;
  g.x = Eigen::Vector3d(0, 1, 3);
  g.y = Eigen::Vector2d(0, 1);
  g.u.resize(2, 3);
  g.u << 0, 1, 3, 0, 1, 3;  // u = x
  g.v.resize(2, 3);
  g.v << 0, 0, 0, 2, 2, 2;  // v = 2 y
  const Eigen::Vector2d f = g.at(2.0, 0.25);
  EXPECT_NEAR(f.x(), 2.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.5, 1e-12);
  EXPECT_NEAR(g.at(-5, 9).y(), 2.0, 1e-12);  // clamped at the border
}

}  // namespace
}  // namespace ilosa::viz
