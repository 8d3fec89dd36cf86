// The push-box task on scripted impedance motions: a push along the line to the goal brings the
// box there, a short push does not, and the contact-loss variant takes the box away mid-push.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/errors.hpp"
#include "tasks/task_registry.hpp"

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

// The probe of the contact's geometry: the pusher sphere led all around the box, a few
// millimetres off its faces and over its top, touches nothing and moves nothing; only where the
// sphere overlaps the box is there a force.
TEST(PushBoxTask, ThePusherTouchesTheBoxOnlyWhereTheyOverlap) {
  Scene scene;
  const TaskProgress start = scene.task->progress();
  const Eigen::Vector3d box(start.metrics.at("box_x_m"), start.metrics.at("box_y_m"), 0.15);
  const double h = 0.05;                            // box_half_size_m
  const double r = 0.015;                           // pusher_radius_m
  auto clearance = [&](const Eigen::Vector3d& p) {  // sphere surface to box surface
    const Eigen::Vector3d d = ((p - box).cwiseAbs() - Eigen::Vector3d::Constant(h)).cwiseMax(0.0);
    return d.norm() - r;
  };
  // A ring around the box at mid-height, then over its top, 8 mm beyond the sphere's reach.
  const double a = h + r + 0.008;
  const std::vector<Eigen::Vector3d> corners = {
      box + Eigen::Vector3d(-a, -a, 0), box + Eigen::Vector3d(a, -a, 0),
      box + Eigen::Vector3d(a, a, 0),   box + Eigen::Vector3d(-a, a, 0),
      box + Eigen::Vector3d(-a, -a, 0), box + Eigen::Vector3d(-a, -a, a),
      box + Eigen::Vector3d(a, a, a),   box + Eigen::Vector3d(-a, a, a)};
  ImpedanceCommand command = scene.robot.command();
  command.stiffness.head<3>().setConstant(1500);
  double min_clearance = 1e9;
  double max_force_apart = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const double t0 = scene.robot.state().time_s;
    const Eigen::Vector3d from = i == 0 ? scene.robot.state().p_WE_m : corners[i - 1];
    const Eigen::Vector3d to = corners[i];
    const double move_s = std::max(0.5, (to - from).norm() / 0.05);
    scene.robot.run(move_s + 0.5, [&](const RobotState& state, control::Robot& robot) {
      const double s = std::min(1.0, (state.time_s - t0) / move_s);
      command.p_WD = from + s * (to - from);
      robot.set_command(command);
      scene.task->observe(state, scene.robot);
      const double c = clearance(state.p_WE_m);
      if (i > 0) min_clearance = std::min(min_clearance, c);
      if (c > 0.0)
        max_force_apart =
            std::max(max_force_apart, scene.task->progress().contact_force_W_n.norm());
    });
  }
  if (scene.robot.reflex())
    std::printf("reflex %s at %.3f s\n", scene.robot.reflex()->limit.c_str(),
                scene.robot.reflex()->at_s);
  const TaskProgress after = scene.task->progress();
  std::printf("probe: closest %.4f m from the box, largest force while apart %.3g N\n",
              min_clearance, max_force_apart);
  EXPECT_FALSE(scene.robot.reflex());
  EXPECT_LT(min_clearance, 0.012);  // the probe did pass close
  EXPECT_EQ(max_force_apart, 0.0);
  EXPECT_LT(after.metrics.at("box_travel_m"), 1e-4);
  EXPECT_LT(after.metrics.at("box_tilt_rad"), 1e-3);

  // Beside the -x face (off it, as on the ring), then 1 cm into it: now the box pushes the
  // hand back out of it (−x).
  double push_back_n = 0.0;
  for (const Eigen::Vector3d& to :
       {Eigen::Vector3d(box + Eigen::Vector3d(-a, 0, 0)),
        Eigen::Vector3d(box + Eigen::Vector3d(-(h + r - 0.01), 0, 0))}) {
    const double t0 = scene.robot.state().time_s;
    const Eigen::Vector3d from = command.p_WD;
    const double move_s = std::max(0.5, (to - from).norm() / 0.05);
    scene.robot.run(move_s + 0.5, [&](const RobotState& state, control::Robot& robot) {
      command.p_WD = from + std::min(1.0, (state.time_s - t0) / move_s) * (to - from);
      robot.set_command(command);
      scene.task->observe(state, scene.robot);
      push_back_n = std::min(push_back_n, scene.task->progress().contact_force_W_n.x());
    });
  }
  EXPECT_FALSE(scene.robot.reflex());
  EXPECT_LT(push_back_n, -1.0);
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
