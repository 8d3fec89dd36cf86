// The push-box task on scripted impedance motions: a push along the line to the goal brings the
// box there, a short push does not, and the contact-loss variant takes the box away mid-push.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/errors.hpp"
#include "tasks/start_pose.hpp"
#include "tasks/task_registry.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::tasks {
namespace {

using control::ImpedanceCommand;
using control::RobotState;
using control::SimbodyPanda;

struct Scene {
  explicit Scene(const ParameterMap& parameters = {})
      : task(make_task("push-box", parameters)), robot(task->robot_options()) {
    task->build_scene(robot);
    task->reset(robot);
  }
  /// The attractor moves linearly from the start to `p_WD` over `move_s`, then holds.
  void drive(const Eigen::Vector3d& p_WD, double K, double move_s, double total_s) {
    ImpedanceCommand command = robot.command();
    const Eigen::Vector3d from = command.p_WD;
    command.stiffness.head<3>().setConstant(K);
    const double t0 = robot.state().time_s;
    robot.run(total_s, [&](const RobotState& state, control::Robot& r) {
      const double s = std::min(1.0, (state.time_s - t0) / move_s);
      command.p_WD = from + s * (p_WD - from);
      r.set_command(command);
      task->observe(state, robot);
    });
  }
  Eigen::Vector3d path_end() const { return task->intent(0).path.back().p_WE_m; }
  /// The arm put at rest with the TCP at `p_WE` (the task's orientation), holding there, after
  /// one control tick: the box's force on the hand (pusher and every sphere of the arm).
  Eigen::Vector3d force_with_tcp_at(const Eigen::Vector3d& p_WE) {
    return force_with_joints_at(joint_configuration_for(p_WE, task->intent(0).Q_WE), p_WE);
  }
  /// The same at joints `q` (that put the TCP at `p_WE`).
  Eigen::Vector3d force_with_joints_at(const control::Vector7d& q, const Eigen::Vector3d& p_WE) {
    const Eigen::Quaterniond Q_WE = task->intent(0).Q_WE;
    robot.set_joint_state(q, control::Vector7d::Zero());
    ImpedanceCommand hold = robot.command();
    hold.p_WD = p_WE;
    hold.Q_WD = Q_WE;
    robot.set_command(hold);
    robot.run_ticks(1);
    task->observe(robot.state(), robot);
    return task->progress().contact_force_W_n;
  }
  std::unique_ptr<Task> task;
  SimbodyPanda robot;
};

TEST(PushBoxTask, TheBoxRestsOnTheTableUntouched) {
  Scene scene;
  scene.drive(scene.task->intent(0).path.front().p_WE_m, 600, 0.1, 0.5);
  const TaskProgress p = scene.task->progress();
  EXPECT_LT(p.metrics.at("box_travel_m"), 1e-3);
  EXPECT_LT(p.metrics.at("box_tilt_rad"), 1e-3);
  EXPECT_EQ(p.contact_force_W_n.norm(), 0.0);
  EXPECT_FALSE(p.success);
  EXPECT_NEAR(p.goal_error_m, 0.25, 1e-3);
}

TEST(PushBoxTask, PushingAlongTheLineBringsTheBoxToTheGoal) {
  Scene scene;
  // 1 cm beyond the path's end: the attractor leads the TCP against the box's friction.
  scene.drive(scene.path_end() + Eigen::Vector3d(0, 0.01, 0), 1000, 4.0, 5.0);
  const TaskProgress p = scene.task->progress();
  std::printf("pushed: box at (%.4f, %.4f), goal error %.4f m, tilt %.3f rad\n",
              p.metrics.at("box_x_m"), p.metrics.at("box_y_m"), p.goal_error_m,
              p.metrics.at("box_tilt_rad"));
  EXPECT_TRUE(p.success);
  EXPECT_LT(p.goal_error_m, 0.02);
  EXPECT_LT(p.metrics.at("box_tilt_rad"), 0.05);
}

TEST(PushBoxTask, AShortPushLeavesTheBoxShortOfTheGoal) {
  Scene scene;
  scene.drive(scene.path_end() - Eigen::Vector3d(0, 0.12, 0), 1000, 3.0, 4.0);
  const TaskProgress p = scene.task->progress();
  EXPECT_GT(p.metrics.at("box_travel_m"), 0.05);  // it moved, not far enough
  EXPECT_FALSE(p.success);
  EXPECT_GT(p.goal_error_m, 0.08);
}

TEST(PushBoxTask, RemovingTheBoxMidPushIsAContactLoss) {
  Scene scene({{"remove_box_at_s", 2.0}});
  // An attractor far beyond the end (clipped 5 cm ahead): resistance gone, the TCP speeds on.
  scene.drive(scene.path_end() + Eigen::Vector3d(0, 0.3, 0), 1000, 4.0, 2.05);
  TaskProgress p = scene.task->progress();
  EXPECT_EQ(p.metrics.at("box_removed"), 1.0);
  scene.drive(scene.path_end() + Eigen::Vector3d(0, 0.3, 0), 1000, 0.01, 1.5);
  p = scene.task->progress();
  std::printf("contact loss: peak speed after %.3f m/s, overshoot %.3f m\n",
              p.metrics.at("peak_speed_after_contact_loss_mps"), p.metrics.at("overshoot_m"));
  EXPECT_EQ(p.contact_force_W_n.norm(), 0.0);
  EXPECT_GT(p.metrics.at("peak_speed_after_contact_loss_mps"), 0.1);
  EXPECT_GT(p.metrics.at("overshoot_m"), 0.1);
  EXPECT_FALSE(p.success);  // ran on past the end

  Scene careful({{"remove_box_at_s", 2.0}});  // stops at the end: success
  careful.drive(careful.path_end(), 1000, 4.0, 5.5);
  EXPECT_TRUE(careful.task->progress().success);
  careful.task->reset(careful.robot);  // the box is back
  EXPECT_EQ(careful.task->progress().metrics.at("box_removed"), 0.0);
  // No contact loss yet: no speed after it (not a 0 that would enter a mean).
  EXPECT_TRUE(std::isnan(careful.task->progress().metrics.at("peak_speed_after_contact_loss_mps")));
  EXPECT_LT(careful.task->progress().metrics.at("box_travel_m"), 1e-9);
}

// A push that ends within about a second (as a learned policy's does): a removal by the clock
// at 3 s would take away a box at rest; removal by progress happens half way, while both move.
TEST(PushBoxTask, RemovalByProgressHappensWhileRobotAndBoxMove) {
  Scene scene({{"remove_box_at_progress", 0.5}});
  scene.drive(scene.path_end() + Eigen::Vector3d(0, 0.01, 0), 1000, 1.0, 3.0);
  const TaskProgress p = scene.task->progress();
  std::printf("removed at %.3f s, progress %.3f, TCP %.3f m/s, box %.3f m/s\n",
              p.metrics.at("contact_loss_at_s"), p.metrics.at("push_progress_at_contact_loss"),
              p.metrics.at("speed_at_contact_loss_mps"),
              p.metrics.at("box_speed_at_contact_loss_mps"));
  EXPECT_EQ(p.metrics.at("box_removed"), 1.0);
  EXPECT_NEAR(p.metrics.at("push_progress_at_contact_loss"), 0.5, 0.02);
  EXPECT_LT(p.metrics.at("contact_loss_at_s"), 1.5);
  EXPECT_GT(p.metrics.at("speed_at_contact_loss_mps"), 0.05);
  EXPECT_GT(p.metrics.at("box_speed_at_contact_loss_mps"), 0.05);

  Scene clock({{"remove_box_at_s", 3.0}});  // the same fast push, removal by the clock
  clock.drive(clock.path_end() + Eigen::Vector3d(0, 0.01, 0), 1000, 1.0, 3.1);
  const TaskProgress late = clock.task->progress();
  EXPECT_EQ(late.metrics.at("box_removed"), 1.0);
  EXPECT_LT(late.metrics.at("box_speed_at_contact_loss_mps"), 0.01);  // the box was at rest

  Scene none;  // no removal: no contact-loss numbers at all
  none.drive(none.path_end(), 1000, 1.0, 1.2);
  EXPECT_TRUE(std::isnan(none.task->progress().metrics.at("contact_loss_at_s")));
  EXPECT_TRUE(std::isnan(none.task->progress().metrics.at("push_progress_at_contact_loss")));
}

// The probe of the contact's geometry, a grid: the arm put at rest with its TCP at every point
// of a 40 × 40 × 20 cm grid (2.5 cm steps) around and over the box, one control tick each: the
// box's force on the hand is zero wherever the pusher and every sphere of the arm are clear of
// the box, and there is a force wherever one of them overlaps it by 1 mm to 2 cm. A 5 kg box
// (the heaviest allowed) so that the deeper overlaps do not throw it in the one tick.
TEST(PushBoxTask, TheBoxPushesTheHandOnlyWhereThePusherOrASphereOfTheArmOverlapsIt) {
  Scene scene({{"box_mass_kg", 5.0}});
  const Eigen::Vector3d box(0.5, -0.1, 0.15);                 // the defaults' box centre
  const double h = 0.05;                                      // box_half_size_m
  const Eigen::Vector3d pusher_E(0, 0, 0.07);                 // pusher_offset_m
  const double pusher_r = 0.015;                              // pusher_radius_m
  auto clearance = [&](const Eigen::Vector3d& c, double r) {  // sphere surface to box surface
    const Eigen::Vector3d d = (c - box).cwiseAbs() - Eigen::Vector3d::Constant(h);
    const double outside = d.cwiseMax(0.0).norm();
    return (outside > 0.0 ? outside : d.maxCoeff()) - r;
  };
  const Eigen::Quaterniond Q_WE = scene.task->intent(0).Q_WE;
  control::Vector7d seed = joint_configuration_for(box + Eigen::Vector3d(0, 0, 0.2), Q_WE);
  int apart = 0, overlapping = 0, unreachable = 0;
  double largest_apart_n = 0.0, smallest_overlapping_n = 1e9;
  for (double dz = 0.0; dz <= 0.2 + 1e-9; dz += 0.025)
    for (double dx = -0.2; dx <= 0.2 + 1e-9; dx += 0.025)
      for (double dy = -0.2; dy <= 0.2 + 1e-9; dy += 0.025) {
        const Eigen::Vector3d tcp = box + Eigen::Vector3d(dx, dy, dz - 0.03);
        scene.task->reset(scene.robot);
        try {  // from the last point's joints, else from the start pose's
          seed = joint_configuration_for(tcp, Q_WE, seed);
        } catch (const InvalidInput&) {
          try {
            seed = joint_configuration_for(tcp, Q_WE);
          } catch (const InvalidInput&) {  // the tool cannot point down there
            ++unreachable;
            continue;
          }
        }
        scene.robot.set_joint_state(seed, control::Vector7d::Zero());
        const control::PandaModel& model = scene.robot.nominal_model();
        double closest = clearance(model.X_WE() * pusher_E, pusher_r);
        for (const control::CollisionSphere& s : scene.robot.options().table.spheres)
          closest = std::min(closest, clearance(model.X_W_link(s.link) * s.p_L_m, s.radius_m));
        // Deeper overlaps would throw even the 5 kg box past the divergence guard in the tick:
        // inside, the probe keeps to the box's outer 2 cm.
        if (closest < -0.02) continue;
        const double f = scene.force_with_joints_at(seed, tcp).norm();
        if (closest > 0.0) {
          ++apart;
          largest_apart_n = std::max(largest_apart_n, f);
        } else if (closest < -0.001) {
          ++overlapping;
          smallest_overlapping_n = std::min(smallest_overlapping_n, f);
        }
      }
  std::printf(
      "grid: %d TCP points clear (largest force %.3g N), %d overlapping by > 1 mm "
      "(smallest force %.3g N), %d out of reach\n",
      apart, largest_apart_n, overlapping, smallest_overlapping_n, unreachable);
  EXPECT_LT(unreachable, 100);
  EXPECT_GT(apart, 1000);
  EXPECT_GT(overlapping, 150);
  EXPECT_EQ(largest_apart_n, 0.0);
  EXPECT_GT(smallest_overlapping_n, 10.0);  // ≥ 2e4 N/m × 1 mm, less the damping of one tick
}

// With the tool pointing down the hand's fingers point along ±y, the push direction: pushing
// with the fingertips (pusher_offset_m 0) at the box's mid-height, the hand's housing (its +y
// side sphere, 7 cm ahead of the TCP, 4.3 cm above it, radius 3 cm) is inside the box while the
// pusher is still 1.5 cm short of its face. The box pushes that sphere out, hard.
TEST(PushBoxTask, TheHandsHousingCollidesWithTheBoxNotOnlyThePusher) {
  Scene scene({{"pusher_offset_m", 0.0}, {"box_mass_kg", 5.0}});
  const Eigen::Vector3d box(0.5, -0.1, 0.15);  // the defaults' box centre
  const Eigen::Vector3d tcp = box - Eigen::Vector3d(0, 0.05 + 0.015 + 0.015, 0);
  const Eigen::Vector3d f = scene.force_with_tcp_at(tcp);
  std::printf("fingertip push 1.5 cm short of the face: force on the hand [%.1f %.1f %.1f] N\n",
              f.x(), f.y(), f.z());
  // The side sphere's centre is 4 cm past the face and 7 mm below the top: it is pushed out
  // through the top face, 3.7 cm deep at 1e5 N/m (before, nothing touched the hand here).
  EXPECT_GT(f.z(), 1000.0);
  // And the box the opposite: after the one tick it moves down into the table at F h / m.
  EXPECT_LT(scene.robot.body(0).V_WB.z(), -0.5);
}

// At the default push stick (the pusher 7 cm below the TCP, the hand 1 cm over the box's top)
// only the pusher meets the box: nothing a few millimetres short of the intent's touch point,
// and 3 mm into the face exactly the pusher's spring (2e4 N/m x 3 mm = 60 N).
TEST(PushBoxTask, AtTheIntentsTouchPointOnlyThePusherMeetsTheBox) {
  Scene scene;
  const Eigen::Vector3d touch = scene.task->intent(0).path[1].p_WE_m;
  EXPECT_EQ(scene.force_with_tcp_at(touch - Eigen::Vector3d(0, 0.002, 0)).norm(), 0.0);
  const Eigen::Vector3d f = scene.force_with_tcp_at(touch + Eigen::Vector3d(0, 0.003, 0));
  std::printf("3 mm into the face: force on the hand [%.2f %.2f %.2f] N\n", f.x(), f.y(), f.z());
  EXPECT_NEAR(f.y(), -60.0, 2.0);
  EXPECT_NEAR(f.x(), 0.0, 0.5);
  EXPECT_LE(std::abs(f.z()), 0.2 * 60.5);  // the pusher's friction, μ = 0.2
}

// The largest force the controller holds with the tool pointing down, 2000 N/m × the 5 cm error
// clip = 100 N along the tool (sideways it holds 60 N, control.Table.TheLargestControllerPush…),
// pressed by the pusher onto the box's top (the box cannot give way downwards), the attractor
// going down at 0.2 m/s, the collision thresholds raised out of reach. Stated bound: the
// pusher's spring, 100 N / 2e4 N/m = 5 mm, plus 1 mm for the impact; the box stays on the table.
TEST(PushBoxTask, TheLargestControllerPressSinksThePusherLessThanTheStatedBound) {
  std::unique_ptr<Task> task = make_task("push-box", {});
  control::SimbodyPandaOptions options = task->robot_options();
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  task->build_scene(robot);
  task->reset(robot);
  const control::BodyId box = 0;  // the scene's only body
  const Eigen::Vector3d box_start = robot.body(box).X_WB.translation();
  const double h = 0.05, r = 0.015, offset = 0.07;  // the defaults
  const Eigen::Vector3d above = box_start + Eigen::Vector3d(0, 0, h + r + offset + 0.002);
  robot.set_joint_state(joint_configuration_for(above, task->intent(0).Q_WE),
                        control::Vector7d::Zero());
  ImpedanceCommand command = robot.command();
  command.p_WD = above;
  command.Q_WD = task->intent(0).Q_WE;
  command.stiffness.head<3>().setConstant(2000);
  double deepest = 0.0, largest_force = 0.0;
  for (int k = 0; k < 3000; ++k) {
    if (k % 10 == 0) {
      command.p_WD.z() = std::max(above.z() - 0.3, command.p_WD.z() - 0.002);
      robot.set_command(command);
      task->observe(robot.state(), robot);
      largest_force = std::max(largest_force, task->progress().contact_force_W_n.z());
    }
    robot.run_ticks(1);
    const Eigen::Vector3d pusher =
        robot.state().p_WE_m + robot.state().Q_WE * Eigen::Vector3d(0, 0, offset);
    const double top = robot.body(box).X_WB.translation().z() + h;
    deepest = std::max(deepest, top - (pusher.z() - r));
  }
  const Eigen::Vector3d box_end = robot.body(box).X_WB.translation();
  std::printf(
      "pressing the box's top with 100 N: the pusher %.2f mm deep (force up to %.1f N), "
      "the box moved %.2f mm\n",
      1e3 * deepest, largest_force, 1e3 * (box_end - box_start).norm());
  EXPECT_FALSE(robot.reflex());
  EXPECT_GT(largest_force, 90.0);
  EXPECT_LT(deepest, 0.006);
  EXPECT_LT(std::abs(box_end.z() - box_start.z()), 0.001);
}

TEST(PushBoxTask, BadParametersAreRejectedWithTheirValues) {
  EXPECT_THAT(
      [] {
        make_task("push-box", {{"box_mass_kg", 0.0}});
      },
      ::testing::ThrowsMessage<InvalidInput>(
          ::testing::HasSubstr("box_mass_kg must be in [0.1, 5], got 0")));
  EXPECT_THAT(
      [] {
        make_task("push-box", {{"mass", 1.0}});
      },
      ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("unknown parameter 'mass'")));
}

}  // namespace
}  // namespace ilosa::tasks
