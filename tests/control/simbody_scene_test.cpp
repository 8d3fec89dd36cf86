// The scene API: bodies with Simbody contact, custom forces, contact shapes on the hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "common/errors.hpp"
#include "control/simbody_panda.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::control {
namespace {

BodySpec box_spec(const Eigen::Vector3d& p_W, double half) {
  BodySpec box;
  box.name = "box";
  box.mass_kg = 1.0;
  box.I_com_kgm2 = Eigen::Matrix3d::Identity() * (2.0 / 3.0) * half * half;
  box.X_WB.translation() = p_W;
  ContactShape brick;
  brick.kind = ShapeKind::kBrick;
  brick.size_m = Eigen::Vector3d::Constant(half);
  box.shapes.push_back(brick);
  return box;
}

TEST(SimbodyScene, ABoxSettlesOnATable) {
  SimbodyPanda robot;  // default contact material at one 1 ms step
  const double table_z = 0.2;
  const double half = 0.05;
  robot.add_half_space(Eigen::Vector3d(0, 0, table_z), Eigen::Vector3d::UnitZ(),
                       ContactMaterialSpec{});
  const BodyId box =
      robot.add_body(box_spec(Eigen::Vector3d(0.6, 0.4, table_z + half + 0.01), half));
  robot.run(1.5);
  const BodyKinematics k = robot.body(box);
  std::printf("box on table: centre height %.5f m (free height %.3f), speed %.2g m/s\n",
              k.X_WB.translation().z(), table_z + half, k.V_WB.head<3>().norm());
  EXPECT_NEAR(k.X_WB.translation().z(), table_z + half, 3e-3);
  EXPECT_LT(k.V_WB.norm(), 1e-2);
  EXPECT_NEAR(k.X_WB.translation().x(), 0.6, 2e-3);
}

TEST(SimbodyScene, CustomForceHoldsABodyOnASpring) {
  SimbodyPanda robot;
  BodySpec spec;
  spec.name = "bob";
  spec.X_WB.translation() = Eigen::Vector3d(0.5, -0.4, 0.3);
  const BodyId bob = robot.add_body(spec);
  const Eigen::Vector3d target(0.5, -0.4, 0.3);
  const double k = 1000.0, d = 60.0;
  robot.add_scene_force([=](ForceContext& context) {
    const BodyKinematics b = context.body(bob);
    const Eigen::Vector3d p = b.X_WB.translation();
    context.apply_force(bob, p, k * (target - p) - d * b.V_WB.head<3>());
  });
  robot.run(2.0);
  const Eigen::Vector3d expected = target - Eigen::Vector3d(0, 0, 9.81 / k);  // m g / k sag
  EXPECT_LT((robot.body(bob).X_WB.translation() - expected).norm(), 1e-4);
}

TEST(SimbodyScene, AHandSphereRestsOnATableTheAttractorIsBelow) {
  // The resting contact is the subject: the impact of the sudden descent would stop the arm on
  // the collision reflex (50 N) before it settles, so the thresholds are out of reach here.
  SimbodyPandaOptions options;
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  const double radius = 0.01;
  const double table_z = 0.45;
  ContactMaterialSpec rubber;
  rubber.stiffness_pa = 1e7;
  ContactShape sphere;
  sphere.kind = ShapeKind::kSphere;
  sphere.size_m.x() = radius;
  sphere.material = rubber;
  robot.add_hand_shape(sphere);
  robot.add_half_space(Eigen::Vector3d(0, 0, table_z), Eigen::Vector3d::UnitZ(), rubber);
  ImpedanceCommand command = robot.command();
  command.p_WD.z() = table_z - 0.02;
  robot.set_command(command);
  robot.run(2.0);
  const double z = robot.state().p_WE_m.z();
  std::printf("hand sphere on table: TCP at %.4f m, surface contact at %.4f m\n", z,
              table_z + radius);
  EXPECT_NEAR(z, table_z + radius, 2e-3);
  EXPECT_LT(robot.state().V_WE.norm(), 1e-2);
}

TEST(SimbodyScene, TooStiffAContactForTheStepIsReportedNotSimulated) {
  auto run = [](int substeps) {
    SimbodyPandaOptions options;
    options.substeps = substeps;
    SimbodyPanda robot(options);
    ContactMaterialSpec stiff;
    stiff.stiffness_pa = 1e7;
    robot.add_half_space(Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d::UnitZ(), stiff);
    BodySpec box = box_spec(Eigen::Vector3d(0.6, 0.4, 0.261), 0.05);
    box.shapes[0].material = stiff;
    const BodyId id = robot.add_body(box);
    robot.run(1.5);
    return robot.body(id).X_WB.translation().z();
  };
  EXPECT_THAT([&] { run(1); }, ::testing::ThrowsMessage<NumericalError>(
                                   ::testing::HasSubstr("raise options.substeps")));
  EXPECT_NEAR(run(4), 0.25, 1e-3);
}

TEST(SimbodyScene, IsFrozenOnceTheSimulationStarts) {
  SimbodyPanda robot;
  robot.run(0.01);
  EXPECT_THAT(
      [&] { robot.add_body(box_spec(Eigen::Vector3d(0.5, 0, 0.1), 0.02)); },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("before the simulation")));
  BodySpec bad;
  bad.mass_kg = -1.0;
  SimbodyPanda fresh;
  EXPECT_THAT([&] { fresh.add_body(bad); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("mass_kg")));
}

}  // namespace
}  // namespace ilosa::control

namespace ilosa::control {
namespace {

TEST(SimbodyScene, SceneContentsListWhatWasAddedForDrawing) {
  SimbodyPanda robot;
  EXPECT_TRUE(robot.scene_contents().bodies.empty());
  robot.add_half_space(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0, 0, 2), {});
  BodySpec box = box_spec(Eigen::Vector3d(0.6, 0.4, 0.2), 0.03);
  box.name = "box";
  robot.add_body(box);
  ContactShape tip;
  tip.size_m.x() = 0.005;
  robot.add_hand_shape(tip);
  const SceneContents& c = robot.scene_contents();
  ASSERT_EQ(c.bodies.size(), 1u);
  EXPECT_EQ(c.bodies[0].name, "box");
  EXPECT_EQ(c.bodies[0].shapes.size(), box.shapes.size());
  ASSERT_EQ(c.half_spaces.size(), 1u);
  EXPECT_EQ(c.half_spaces[0].n_W, Eigen::Vector3d::UnitZ());  // normalised
  EXPECT_DOUBLE_EQ(c.half_spaces[0].p_W.z(), 0.1);
  ASSERT_EQ(c.hand_shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.hand_shapes[0].size_m.x(), 0.005);
}

}  // namespace
}  // namespace ilosa::control
