#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "viz/paper_figures.hpp"
#include "viz_test_support.hpp"

namespace ilosa::viz {
namespace {

using ::testing::HasSubstr;

// A field converging on the line y = 0.2 while moving along +x, scaled by `gain`.
FieldPanel converging_panel(const std::string& title, double gain) {
  FieldPanel p;
  p.title = title;
  p.force = sample_vector_field(
      [gain](double, double y) { return Eigen::Vector2d(gain * 2, gain * 20 * (0.2 - y)); },
      {0.3, 0.7}, {0.0, 0.4}, 12, 12);
  Eigen::MatrixXd demo(20, 2);
  for (int i = 0; i < 20; ++i) demo.row(i) << 0.3 + 0.02 * i, 0.2;
  p.trajectories.push_back({demo, "demonstration", std::nullopt, false});
  return p;
}

TEST(VizPaperFigures, UnplugFieldsShareOneColourScale) {
  const auto figure =
      make_unplug_fields_figure(converging_panel("single", 1), converging_panel("multiple", 2));
  const auto left = figure->axes(0, 0).colorbar(), right = figure->axes(0, 1).colorbar();
  ASSERT_TRUE(left && right);
  EXPECT_DOUBLE_EQ(left->scale.max, right->scale.max);
  EXPECT_NEAR(left->scale.max, 2 * std::hypot(2.0, 20 * 0.2), 1e-9);
  const Image image = figure->render();
  EXPECT_EQ(image.width, 1500);
  EXPECT_EQ(figure->axes(0, 1).options().title, "multiple");
}

TEST(VizPaperFigures, FieldFiguresDrawTheirOverlays) {
  FieldPanel p = converging_panel("wiping", 1);
  p.ellipse_centers.resize(3, 2);
  p.ellipse_centers << 0.35, 0.2, 0.5, 0.2, 0.65, 0.2;
  Eigen::Matrix2d K;
  K << 800, 0, 0, 300;
  p.stiffness = {K, K, K};
  Eigen::MatrixXd box(4, 2);
  box << 0.45, 0.3, 0.55, 0.3, 0.55, 0.38, 0.45, 0.38;
  p.obstacles.push_back(box);
  p.goal = Eigen::Vector2d(0.68, 0.2);
  for (const auto& make :
       {make_push_box_field_figure, make_wiping_field_figure, make_obstacle_field_figure}) {
    const auto figure = make(p);
    const Image image = figure->render();
    const Axes& ax = figure->axes();
    // The obstacle is filled grey at its centre.
    const Eigen::Vector2d c = ax.to_pixel(0.5, 0.34);
    EXPECT_LE(testing::color_distance(image.at(static_cast<int>(c.x()), static_cast<int>(c.y())),
                                      Rgb{190, 190, 190}),
              60);
  }
  p.trajectories.clear();
  EXPECT_THROW(make_obstacle_field_figure(p), InvalidInput);
  p.obstacles[0].resize(2, 2);
  try {
    make_wiping_field_figure(p);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("obstacles[0]"));
  }
}

TEST(VizPaperFigures, ContactLossSpeedFigureChecksItsProfiles) {
  SpeedProfile a{"constant stiffness", Eigen::VectorXd::LinSpaced(50, 0, 0.5),
                 Eigen::VectorXd::Constant(50, 0.05)};
  SpeedProfile b = a;
  b.label = "ILoSA";
  const auto figure = make_contact_loss_speed_figure({a, b}, 0.3);
  EXPECT_NO_THROW(figure->render());
  b.speed_m_per_s(3) = std::nan("");
  try {
    make_contact_loss_speed_figure({a, b}, 0.3);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("profiles[1]"));
    EXPECT_THAT(e.what(), HasSubstr("ILoSA"));
  }
  EXPECT_THROW(make_contact_loss_speed_figure({}, 0.3), InvalidInput);
  EXPECT_THROW(make_contact_loss_speed_figure({a}, std::nan("")), InvalidInput);
}

TEST(VizPaperFigures, VarianceFurrowsUseThePriorAsTheTopOfTheScale) {
  FurrowPanel one;
  one.title = "one demonstration";
  one.variance = sample_scalar_field(
      [](double, double y) { return 5e-4 * (1 - std::exp(-40 * (y - 0.2) * (y - 0.2))); }, {0, 1},
      {0, 0.4}, 40, 40);
  one.training_points.resize(2, 2);
  one.training_points << 0.2, 0.2, 0.8, 0.2;
  one.prior_variance = 6e-4;
  FurrowPanel three = one;
  three.title = "three demonstrations";
  const auto figure = make_variance_furrows_figure(one, three);
  const auto bar = figure->axes(0, 1).colorbar();
  ASSERT_TRUE(bar.has_value());
  EXPECT_DOUBLE_EQ(bar->scale.min, 0);
  EXPECT_DOUBLE_EQ(bar->scale.max, 6e-4);
  three.training_points.resize(0, 2);
  try {
    make_variance_furrows_figure(one, three);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("three demonstrations"));
  }
}

}  // namespace
}  // namespace ilosa::viz
