// The table under the simulated Panda: no force above it, the arm and held objects stop on it,
// and the largest force the controller can press with sinks a sphere less than the stated bound.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/simbody_panda.hpp"
#include "control/table.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::control {
namespace {

/// Lowest point of all the table's spheres at the arm's current pose (m, in W).
double lowest_sphere_point(const SimbodyPanda& robot, const std::vector<CollisionSphere>& extra) {
  const PandaModel& model = robot.nominal_model();
  double lowest = 1e9;
  std::vector<CollisionSphere> spheres = robot.options().table.spheres;
  spheres.insert(spheres.end(), extra.begin(), extra.end());
  for (const CollisionSphere& s : spheres) {
    const Eigen::Vector3d c = model.X_W_link(s.link) * s.p_L_m;
    lowest = std::min(lowest, c.z() - s.radius_m);
  }
  return lowest;
}

TEST(Table, ForceOnlyWhereASphereIsBelowThePlane) {
  TableOptions table;
  table.z_m = 0.1;
  const Eigen::Vector3d v(0.2, -0.1, -0.3);
  // A grid of centres from 0.5 m below to 0.5 m above, over 2 m: force iff the sphere dips in.
  for (double x = -1.0; x <= 1.0; x += 0.25)
    for (double z = -0.4; z <= 0.6; z += 0.01) {
      const Eigen::Vector3d f = table_force_on_sphere(table, Eigen::Vector3d(x, 0.3, z), 0.05, v);
      if (z - 0.05 >= 0.1 - 1e-12) {
        EXPECT_EQ(f.norm(), 0.0) << "x " << x << " z " << z;
      } else {
        EXPECT_GT(f.z(), 0.0) << "x " << x << " z " << z;
        EXPECT_LE(f.head<2>().norm(), table.friction * f.z() + 1e-12);
      }
    }
}

TEST(Table, APassiveArmDroppedOntoTheTableComesToRestOnIt) {
  SimbodyPandaOptions options;
  options.controller_enabled = false;   // motors off: gravity drops the arm
  options.reflexes = ReflexMode::kOff;  // (the real arm would brake; here it must fall)
  options.joint_friction = true;
  SimbodyPanda robot(options);
  double lowest = 1e9, last_second_speed = 0.0;
  const int ticks = 6000;
  for (int k = 0; k < ticks; ++k) {
    robot.run_ticks(1);
    lowest = std::min(lowest, lowest_sphere_point(robot, {}));
    if (k >= ticks - 1000)
      last_second_speed =
          std::max(last_second_speed, robot.state().qd_rad_per_s.cwiseAbs().maxCoeff());
  }
  std::printf(
      "dropped arm: lowest sphere point %.4f m, TCP z %.4f m, |qd| <= %.2g rad/s in the "
      "last second\n",
      lowest, robot.state().p_WE_m.z(), last_second_speed);
  const double resting = lowest_sphere_point(robot, {});
  EXPECT_GT(lowest, -0.015);   // stated bound for the impact of a ~3 m/s fall: 1.5 cm
  EXPECT_GT(resting, -0.002);  // at rest: the arm's weight sinks it less than 2 mm
  EXPECT_LT(resting, 0.0);     // it did reach the table and lies on it
  EXPECT_LT(last_second_speed, 0.02);
}

TEST(Table, TheLargestControllerPressSinksLessThanTheStatedBound) {
  // The attractor goes down at 0.2 m/s to 30 cm below the table under the TCP: the clipped
  // error makes 2000 N/m x 0.05 m = 100 N, the largest push the arm can hold with the tool
  // pointing down (the push acts 8.8 cm off joint 6's axis: 8.8 Nm of its 12; at 5000 N/m the
  // wrist saturates and buckles, and a faster descent breaks the joint velocity limit). 100 N
  // is beyond the collision reflex's 50 N: the thresholds are raised out of reach, as a lab
  // pressing this hard would configure them.
  SimbodyPandaOptions options;
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  const Eigen::Vector3d held_tip_E(0.0, 0.0, 0.05);  // a held rod 5 cm beyond the TCP
  robot.add_held_sphere(held_tip_E, 0.005);
  const CollisionSphere held{7, robot.nominal_model().X_7E() * held_tip_E, 0.005};
  ImpedanceCommand cmd = robot.command();
  cmd.p_WD = robot.state().p_WE_m;
  cmd.stiffness << 2000, 2000, 2000, 30, 30, 30;
  double lowest = 1e9;
  for (int k = 0; k < 5000; ++k) {
    if (k % 10 == 0) {
      cmd.p_WD.z() = std::max(-0.3, cmd.p_WD.z() - 0.2 * 0.01);
      robot.set_command(cmd);
    }
    robot.run_ticks(1);
    lowest = std::min(lowest, lowest_sphere_point(robot, {held}));
  }
  const double tip_z = (robot.state().p_WE_m + robot.state().Q_WE * held_tip_E).z() - 0.005;
  std::printf("pressing 100 N: lowest point %.4f m, held tip %.4f m, reflex: %s\n", lowest, tip_z,
              robot.reflex() ? robot.reflex()->limit.c_str() : "none");
  EXPECT_FALSE(robot.reflex());
  EXPECT_GT(lowest, -0.0025);  // stated: 1 mm at 100 N (1e5 N/m), 2.5 mm in the impact
  EXPECT_GT(tip_z, -0.0012);
  EXPECT_LT(tip_z, 0.0);  // it is the held tip that stands on the table
}

TEST(Table, AnObstacleBoxPushesASphereOnlyWhereTheyOverlap) {
  ObstacleBox box;
  box.min_W_m = Eigen::Vector3d(0.3, -0.1, 0.3);
  box.max_W_m = Eigen::Vector3d(0.6, 0.2, 0.35);
  const double r = 0.03;
  const Eigen::Vector3d v(0.1, -0.2, 0.05);
  int touching = 0;
  for (double x = 0.1; x <= 0.8; x += 0.01)
    for (double y = -0.3; y <= 0.4; y += 0.02)
      for (double z = 0.2; z <= 0.45; z += 0.005) {
        const Eigen::Vector3d c(x, y, z);
        const Eigen::Vector3d closest = c.cwiseMax(box.min_W_m).cwiseMin(box.max_W_m);
        const SphereContact f = obstacle_force_on_sphere(box, c, r, v);
        if ((c - closest).norm() >= r) {
          EXPECT_EQ(f.f_W.norm(), 0.0) << c.transpose();
          continue;
        }
        ++touching;
        EXPECT_GT(f.penetration_m, 0.0);
        // Never pulling: the force points out of the box, from the contact towards the centre
        // (or out through the nearest face for a centre inside).
        EXPECT_GE(f.f_W.dot(c - closest), 0.0) << c.transpose();
        EXPECT_LE(f.f_W.norm(), box.stiffness_n_per_m * f.penetration_m + 300.0 * v.norm() + 1e-9);
      }
  EXPECT_GT(touching, 100);
}

TEST(Table, EveryLinksSphereAndAHeldOneCollideWithAnObstacleBox) {
  // One small box under each sphere's lowest point, 5 mm into it: each box pushes the arm up.
  SimbodyPandaOptions options;
  options.reflexes = ReflexMode::kOff;
  SimbodyPanda robot(options);
  const Eigen::Vector3d held_E(0.0, 0.0, 0.04);  // a held pad 4 cm beyond the TCP
  robot.add_held_sphere(held_E, 0.02);
  std::vector<CollisionSphere> spheres = robot.options().table.spheres;
  spheres.push_back({7, robot.nominal_model().X_7E() * held_E, 0.02});
  const PandaModel& model = robot.nominal_model();
  std::vector<int> boxes;
  std::vector<ObstacleBox> added;
  const auto robot_box = [&](const SimbodyPanda&, int id) { return added[id]; };
  for (const CollisionSphere& s : spheres) {
    const Eigen::Vector3d c = model.X_W_link(s.link) * s.p_L_m;
    ObstacleBox box;
    box.min_W_m = c - Eigen::Vector3d(0.002, 0.002, s.radius_m + 0.02);
    box.max_W_m = c + Eigen::Vector3d(0.002, 0.002, 0.005 - s.radius_m);
    boxes.push_back(robot.add_obstacle_box(box));
    added.push_back(box);
  }
  std::vector<Eigen::Vector3d> centres;
  for (const CollisionSphere& s : spheres) centres.push_back(model.X_W_link(s.link) * s.p_L_m);
  robot.run_ticks(1);  // the forces of the first step, at the start pose at rest
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Eigen::Vector3d f = robot.obstacle_force_W(boxes[i]);
    // Its own sphere is pushed up by 5 mm of penetration (and a box may reach others too).
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < spheres.size(); ++j)
      expected += obstacle_force_on_sphere(robot_box(robot, boxes[i]), centres[j],
                                           spheres[j].radius_m, Eigen::Vector3d::Zero())
                      .f_W;
    EXPECT_GT(f.norm(), 0.0) << "sphere " << i << " on link " << spheres[i].link;
    EXPECT_LT((f - expected).norm(), 1e-9) << "sphere " << i << " on link " << spheres[i].link;
    EXPECT_NEAR(obstacle_force_on_sphere(robot_box(robot, boxes[i]), centres[i],
                                         spheres[i].radius_m, Eigen::Vector3d::Zero())
                    .f_W.z(),
                1e5 * 0.005, 1e-6);
  }
}

TEST(Table, TheLargestControllerPushIntoAnObstacleSinksTheHandLessThanTheStatedBound) {
  // A wall 2 cm beyond the hand's side (+y: the fingers' direction at the start pose) and the
  // attractor running into it at 5 cm/s to 15 cm beyond: the clipped error pushes with
  // 1200 N/m x 0.05 m = 60 N, about the most the arm holds sideways (the wall's push acts on the
  // hand's side, 10-20 cm off the wrist's axes: at 70 N joints 5-7 saturate their 12 Nm and the
  // arm buckles into a joint velocity reflex). The collision thresholds are out of reach, as in
  // the press above.
  SimbodyPandaOptions options;
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  const PandaModel& model = robot.nominal_model();
  double reach_y = -1e9;  // the arm's furthest point along +y
  for (const CollisionSphere& s : robot.options().table.spheres)
    reach_y = std::max(reach_y, (model.X_W_link(s.link) * s.p_L_m).y() + s.radius_m);
  ObstacleBox wall;
  wall.min_W_m = Eigen::Vector3d(0.0, reach_y + 0.02, 0.0);
  wall.max_W_m = Eigen::Vector3d(1.0, reach_y + 0.5, 1.0);
  const int id = robot.add_obstacle_box(wall);
  ImpedanceCommand cmd = robot.command();
  cmd.stiffness << 1200, 1200, 1200, 30, 30, 30;
  double deepest = 0.0, largest_n = 0.0;
  const double y0 = cmd.p_WD.y();
  for (int k = 0; k < 4000; ++k) {
    if (k % 10 == 0) {
      cmd.p_WD.y() = std::min(y0 + 0.15, cmd.p_WD.y() + 0.05 * 0.01);
      robot.set_command(cmd);
    }
    robot.run_ticks(1);
    for (const CollisionSphere& s : robot.options().table.spheres)
      deepest =
          std::max(deepest, (model.X_W_link(s.link) * s.p_L_m).y() + s.radius_m - wall.min_W_m.y());
    largest_n = std::max(largest_n, robot.obstacle_force_W(id).norm());
  }
  std::printf("pushing into a wall: deepest %.2f mm, largest force %.1f N, at the end %.1f N\n",
              1e3 * deepest, largest_n, robot.obstacle_force_W(id).norm());
  EXPECT_FALSE(robot.reflex()) << robot.reflex()->limit << " of " << robot.reflex()->joint << " at "
                               << robot.reflex()->at_s << " value " << robot.reflex()->value;
  EXPECT_GT(robot.obstacle_force_W(id).norm(), 50.0);  // it does push hard
  EXPECT_LT(robot.obstacle_force_W(id).y(), 0.0);      // back out of the wall
  EXPECT_LT(deepest, 0.0025);  // stated: 0.6 mm at 60 N (1e5 N/m), 2.5 mm in the impact
}

}  // namespace
}  // namespace ilosa::control
