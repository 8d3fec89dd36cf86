#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "viz/figure.hpp"
#include "viz/line_plot.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using testing::color_distance;
using ::testing::HasSubstr;

TEST(VizFigure, NiceTicksUseRoundStepsInsideTheRange) {
  EXPECT_EQ(nice_ticks({0, 1}, 6), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(nice_ticks({-0.13, 0.37}, 6), (std::vector<double>{-0.1, 0, 0.1, 0.2, 0.3}));
  const auto t = nice_ticks({3, 1003}, 5);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 200);  // step 200: 200 … 1000
  EXPECT_DOUBLE_EQ(t.back(), 1000);
}

TEST(VizFigure, TicksSitAtTheirPixelPositions) {
  FigureOptions fo;
  fo.width_px = 600;
  fo.height_px = 400;
  Figure figure(fo);
  Axes& ax = figure.axes();
  ax.options().x_range = Range{0, 1};
  ax.options().y_range = Range{-2, 2};
  const PixelRect a = ax.plot_area();
  const auto xt = ax.x_ticks();
  ASSERT_EQ(xt.size(), 6u);
  for (const auto& t : xt) EXPECT_NEAR(t.pixel, a.x + t.value * a.width, 1e-9) << t.label;
  EXPECT_EQ(xt[1].label, "0.2");
  const auto yt = ax.y_ticks();
  ASSERT_FALSE(yt.empty());
  for (const auto& t : yt) {
    EXPECT_NEAR(t.pixel, a.y + a.height - (t.value + 2) / 4 * a.height, 1e-9) << t.label;
  }
  // The tick marks are drawn there: dark pixels just below the frame at each x tick.
  const Image image = figure.render();
  const int below = a.y + a.height + 3;
  for (const auto& t : xt) {
    const int px = static_cast<int>(std::floor(t.pixel));
    const int dark = testing::count_pixels(image, px - 1, below, px + 2, below + 1, [](Rgb c) {
      return color_distance(c, colors::kBlack) < 140;
    });
    EXPECT_GE(dark, 1) << "no tick mark at x = " << t.value;
  }
  // … and not half-way between two ticks.
  const int mid = static_cast<int>(0.5 * (xt[1].pixel + xt[2].pixel));
  EXPECT_EQ(testing::count_pixels(image, mid - 1, below, mid + 2, below + 1,
                                  [](Rgb c) { return color_distance(c, colors::kBlack) < 140; }),
            0);
}

// Long tick labels ("-0.0250") and a y label: the margin grows so that the rotated label lies
// wholly inside the figure, beside the tick labels, not cut off at the figure's left edge.
TEST(VizFigure, TheYLabelIsNotClippedBesideLongTickLabels) {
  FigureOptions fo;
  fo.width_px = 600;
  fo.height_px = 400;
  Figure figure(fo);
  Axes& ax = figure.axes();
  ax.options().x_range = Range{0, 1};
  ax.options().y_range = Range{-0.0125, 0.0};  // ticks every 0.0025: "-0.0125"
  ax.options().y_label = "y [m] (board)";
  const PixelRect a = ax.plot_area();
  const Image image = figure.render();
  const auto dark = [](Rgb c) { return color_distance(c, colors::kBlack) < 140; };
  EXPECT_EQ(testing::count_pixels(image, 0, 0, 2, image.height, dark), 0)
      << "something is cut off at the left edge";
  int widest = 0;
  for (const auto& t : ax.y_ticks()) widest = std::max(widest, static_cast<int>(t.label.size()));
  ASSERT_GE(widest, 7);
  // The label: dark pixels left of the tick labels' column (each character is ≥ 5 px wide).
  EXPECT_GT(testing::count_pixels(image, 0, a.y, a.x - 5 * widest - 8, a.y + a.height, dark), 20);
}

TEST(VizFigure, ToPixelAndToDataAreInverse) {
  Figure figure;
  Axes& ax = figure.axes();
  ax.options().x_range = Range{-0.5, 0.7};
  ax.options().y_range = Range{0.1, 0.3};
  ax.options().equal_aspect = true;
  const Eigen::Vector2d p = ax.to_pixel(0.2, 0.25);
  const Eigen::Vector2d d = ax.to_data(p.x(), p.y());
  EXPECT_NEAR(d.x(), 0.2, 1e-12);
  EXPECT_NEAR(d.y(), 0.25, 1e-12);
  EXPECT_NEAR(ax.x_scale(), ax.y_scale(), 0.02 * ax.x_scale());  // rounding to whole pixels
}

TEST(VizFigure, RangesFitTheLayersWithPadding) {
  Figure figure;
  Axes& ax = figure.axes();
  draw_line(ax, Eigen::Vector2d(1, 3), Eigen::Vector2d(10, 20));
  EXPECT_NEAR(ax.x_range().min, 0.9, 1e-12);
  EXPECT_NEAR(ax.x_range().max, 3.1, 1e-12);
  EXPECT_NEAR(ax.y_range().min, 9.5, 1e-12);
  EXPECT_NEAR(ax.y_range().max, 20.5, 1e-12);
}

Image labelled_plot(double last_y) {
  FigureOptions fo;
  fo.title = "speed profile";
  Figure figure(fo);
  Axes& ax = figure.axes();
  ax.options().title = "contact loss";
  ax.options().x_label = "s [m]";
  ax.options().y_label = "speed [m/s]";
  draw_line(ax, Eigen::Vector3d(0, 0.5, 1), Eigen::Vector3d(0, 0.2, last_y), {{}, 2, false, "v"});
  return figure.render();
}

TEST(VizFigure, IdenticalInputGivesIdenticalPngBytes) {
  const std::string a = encode_png(labelled_plot(0.1));
  const std::string b = encode_png(labelled_plot(0.1));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == encode_png(labelled_plot(0.15)));
}

TEST(VizFigure, SavePngWritesTheEncodedBytes) {
  const std::string path = ::testing::TempDir() + "viz_figure_test.png";
  const Image image = labelled_plot(0.1);
  save_png(image, path);
  EXPECT_EQ(read_file(path), encode_png(image));
  EXPECT_THROW(save_png(image, "/nonexistent-dir/x.png"), InvalidInput);
}

TEST(VizFigure, BadRangesAndSizesNameTheField) {
  try {
    parse_range("1:0", "--range x");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("--range x"));
    EXPECT_THAT(e.what(), HasSubstr("1:0"));
  }
  EXPECT_THROW(parse_range("a:1", "r"), InvalidInput);
  EXPECT_THROW(parse_range("0:nan", "r"), InvalidInput);
  EXPECT_THROW(parse_range("0:1:2", "r"), InvalidInput);
  EXPECT_EQ(parse_range("-0.5:2e-1", "r").max, 0.2);
  FigureOptions fo;
  fo.width_px = 10;
  try {
    Figure f(fo);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("width_px"));
    EXPECT_THAT(e.what(), HasSubstr("10"));
  }
  Figure figure;
  figure.axes().options().x_range = Range{1, 1};
  EXPECT_THROW(figure.render(), InvalidInput);
  EXPECT_THROW(figure.axes(0, 1), InvalidInput);
}

TEST(VizFigure, PanelsOfAGridDoNotOverlap) {
  FigureOptions fo;
  fo.width_px = 900;
  fo.height_px = 400;
  fo.cols = 2;
  Figure figure(fo);
  const PixelRect left = figure.axes(0, 0).plot_area(), right = figure.axes(0, 1).plot_area();
  EXPECT_LT(left.x + left.width, right.x);
  EXPECT_EQ(left.width, right.width);
}

}  // namespace
}  // namespace ilosa::viz
