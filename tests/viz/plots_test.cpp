// Trajectories, stiffness ellipses and line plots.
#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/ellipses.hpp"
#include "viz/line_plot.hpp"
#include "viz/trajectories.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using testing::color_distance;
using ::testing::HasSubstr;

int count_color(const Image& image, Rgb color, int tolerance = 10) {
  return testing::count_pixels(image, 0, 0, image.width, image.height,
                               [&](Rgb p) { return color_distance(p, color) <= tolerance; });
}

TEST(VizTrajectories, OverlaidTrajectoriesGetTheirColoursAndALegend) {
  Figure figure;
  Axes& ax = figure.axes();
  Eigen::MatrixXd a(3, 2), b(2, 2);
  a << 0, 0, 0.5, 0.5, 1, 0;
  b << 0, 1, 1, 1;
  draw_trajectories(ax, {{a, "first", Rgb{255, 0, 0}, false}, {b, "second", std::nullopt, true}});
  const Image image = figure.render();
  EXPECT_GT(count_color(image, Rgb{255, 0, 0}), 100);
  EXPECT_GT(count_color(image, colors::cycle(0)), 30);  // the second takes the first cycle colour
  // The midpoint of the first trajectory's first segment is red.
  const Eigen::Vector2d p = ax.to_pixel(0.25, 0.25);
  EXPECT_LE(
      color_distance(image.at(static_cast<int>(p.x()), static_cast<int>(p.y())), Rgb{255, 0, 0}),
      60);
}

TEST(VizTrajectories, EmptyOrNanTrajectoryIsAnErrorNamingIt) {
  Figure figure;
  EXPECT_THROW(draw_trajectories(figure.axes(), {}), InvalidInput);
  Eigen::MatrixXd ok(2, 2), bad(2, 2);
  ok << 0, 0, 1, 1;
  bad << 0, 0, std::nan(""), 1;
  try {
    draw_trajectories(figure.axes(), {{ok, "", {}, false}, {bad, "", {}, false}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("trajectories[1].points row 1"));
  }
  try {
    draw_trajectories(figure.axes(), {{Eigen::MatrixXd(1, 2), "", {}, false}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("trajectories[0].points"));
  }
}

TEST(VizEllipses, StifferDirectionIsTheLongerAxis) {
  Figure figure;
  Axes& ax = figure.axes();
  ax.options().x_range = Range{-1, 1};
  ax.options().y_range = Range{-1, 1};
  ax.options().equal_aspect = true;
  Eigen::MatrixXd centers(1, 2);
  centers << 0, 0;
  Eigen::Matrix2d K;
  K << 1000, 0, 0, 250;  // N/m: stiff along x
  StiffnessEllipseOptions options;
  options.metres_per_n_per_m = 0.5 / 1000;  // 0.5 m along x, 0.125 m along y
  draw_stiffness_ellipses(ax, centers, {K}, options);
  const Image image = figure.render();
  const auto red_near = [&](double x, double y) {
    const Eigen::Vector2d p = ax.to_pixel(x, y);
    return testing::count_pixels(image, static_cast<int>(p.x()) - 2, static_cast<int>(p.y()) - 2,
                                 static_cast<int>(p.x()) + 3, static_cast<int>(p.y()) + 3,
                                 [](Rgb c) { return color_distance(c, colors::kRed) < 60; });
  };
  EXPECT_GT(red_near(0.5, 0), 0);
  EXPECT_GT(red_near(0, 0.125), 0);
  EXPECT_EQ(red_near(0, 0.5), 0);
  EXPECT_EQ(red_near(0.25, 0), 0);
  Eigen::Matrix2d negative;
  negative << -1, 0, 0, 1;
  EXPECT_THROW(draw_stiffness_ellipses(ax, centers, {negative}), InvalidInput);
  EXPECT_THROW(draw_stiffness_ellipses(ax, centers, {}), InvalidInput);
}

TEST(VizLinePlot, LinePassesThroughItsPoints) {
  Figure figure;
  Axes& ax = figure.axes();
  const Eigen::Vector3d s(0, 0.1, 0.2), v(0.05, 0.05, 0.3);
  draw_line(ax, s, v, {Rgb{0, 0, 255}, 2, false, "with stiffness"});
  draw_vertical_line(ax, 0.1, {Rgb{0, 200, 0}, 1, true, "contact loss"});
  const Image image = figure.render();
  const Eigen::Vector2d mid = ax.to_pixel(0.05, 0.05);
  EXPECT_LE(color_distance(image.at(static_cast<int>(mid.x()), static_cast<int>(mid.y())),
                           Rgb{0, 0, 255}),
            80);
  EXPECT_GT(count_color(image, Rgb{0, 200, 0}, 30), 50);
  try {
    draw_line(ax, Eigen::Vector2d(0, 1), Eigen::Vector2d(0, std::nan("")), {}, "speed");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("speed.y(1)"));
  }
  EXPECT_THROW(draw_line(ax, Eigen::VectorXd(0), Eigen::VectorXd(0)), InvalidInput);
  EXPECT_THROW(draw_line(ax, Eigen::Vector2d(0, 1), Eigen::Vector3d(0, 1, 2)), InvalidInput);
}

}  // namespace
}  // namespace ilosa::viz
