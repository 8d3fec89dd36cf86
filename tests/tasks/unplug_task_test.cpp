// The unplug task on scripted impedance motions: the detent holds below its release force and
// lets go above it, the holding force vanishes, and the success test tells a plug carried to the
// goal from one carried elsewhere.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "common/errors.hpp"
#include "tasks/task_registry.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::tasks {
namespace {

using control::ImpedanceCommand;
using control::RobotState;
using control::SimbodyPanda;

struct Scene {
  explicit Scene(const ParameterMap& parameters = {})
      : task(make_task("unplug", parameters)), robot(task->robot_options()) {
    task->build_scene(robot);
    task->reset(robot);
  }
  /// Runs with the attractor moving linearly from its current place to `p_WD` over `move_s`,
  /// then held, with translational stiffness K (N/m) on every axis.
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
  Eigen::Vector3d seat() const { return task->intent(0).path.front().p_WE_m; }
  Eigen::Vector3d goal() const { return task->intent(0).goal_W_m; }
  std::unique_ptr<Task> task;
  SimbodyPanda robot;
};

// The largest force the controller holds along the tool with the tool pointing down: 2000 N/m ×
// the 5 cm error clip = 100 N (control.Table.TheLargestControllerPress…: at 5000 N/m the wrist
// buckles). The attractor goes down at 0.2 m/s to 30 cm below the seat; the collision
// thresholds are raised out of reach, as a lab pressing this hard would. The seated plug stands
// on the hole's bottom (1e5 N/m) in parallel with the latched detent (1e4 N/m): 100 N sink it
// 0.9 mm (stated bound 1.5 mm with the impact). Without the bottom under a latched plug the
// detent alone let it sink 1 cm through the block.
TEST(UnplugTask, TheLargestControllerPressSinksTheSeatedPlugLessThanTheStatedBound) {
  std::unique_ptr<Task> task = make_task("unplug", {});
  control::SimbodyPandaOptions options = task->robot_options();
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  SimbodyPanda robot(options);
  task->build_scene(robot);
  task->reset(robot);
  const double seat_z = robot.state().p_WE_m.z();
  ImpedanceCommand command = robot.command();
  command.stiffness.head<3>().setConstant(2000);
  double lowest = seat_z;
  for (int k = 0; k < 3000; ++k) {
    if (k % 10 == 0) {
      command.p_WD.z() = std::max(seat_z - 0.3, command.p_WD.z() - 0.002);
      robot.set_command(command);
      task->observe(robot.state(), robot);
    }
    robot.run_ticks(1);
    lowest = std::min(lowest, robot.state().p_WE_m.z());
  }
  const double socket_force = task->progress().contact_force_W_n.z();
  std::printf("pressing the seated plug with 100 N: sinks %.2f mm, the socket holds %.1f N\n",
              1e3 * (seat_z - lowest), socket_force);
  EXPECT_FALSE(robot.reflex());
  EXPECT_GT(socket_force, 90.0);  // the press did reach the socket
  EXPECT_LT(seat_z - lowest, 0.0015);
  EXPECT_EQ(task->progress().metrics.at("released"), 0.0);
}

TEST(UnplugTask, StartsSeatedAndStaysThere) {
  Scene scene;
  EXPECT_LT((scene.robot.state().p_WE_m - scene.seat()).norm(), 1e-4);
  scene.drive(scene.seat(), 600, 0.1, 0.5);
  const TaskProgress p = scene.task->progress();
  EXPECT_EQ(p.metrics.at("released"), 0.0);
  EXPECT_LT((scene.robot.state().p_WE_m - scene.seat()).norm(), 1e-3);
  EXPECT_FALSE(p.success);
}

TEST(UnplugTask, TheDetentHoldsBelowTheReleaseForceAndLetsGoAboveIt) {
  Scene scene;  // release at 30 N
  // The controller clips the error at 5 cm: K = 400 N/m pulls with at most 20 N.
  // Slowly (the force ramps over 0.5 s, much longer than the plug's 0.1 s period on the detent
  // spring), so the holding force is the static pull and not a step response's overshoot.
  const Eigen::Vector3d above = scene.seat() + Eigen::Vector3d(0, 0, 0.1);
  scene.drive(scene.seat(), 400, 0.1, 0.3);  // the stiffness filter settles at 400 N/m first
  scene.drive(above, 400, 1.0, 1.5);
  TaskProgress p = scene.task->progress();
  std::printf("pull at K = 400: peak holding force %.2f N, travel %.4f m\n",
              p.metrics.at("peak_pull_force_n"), p.metrics.at("plug_travel_m"));
  EXPECT_EQ(p.metrics.at("released"), 0.0);
  EXPECT_NEAR(p.metrics.at("peak_pull_force_n"), 20.0, 2.0);
  EXPECT_NEAR(p.metrics.at("peak_detent_force_n"), 20.0, 2.0);
  EXPECT_NEAR(p.contact_force_W_n.z(), -20.0, 2.0);  // the socket pulls the plug back

  scene.drive(above, 1000, 0.01, 1.0);  // up to 50 N
  p = scene.task->progress();
  std::printf(
      "pull at K = 1000: released at %.3f s, peak holding force %.2f N, speed after "
      "release %.3f m/s\n",
      p.metrics.at("release_time_s"), p.metrics.at("peak_pull_force_n"),
      p.metrics.at("peak_speed_after_release_mps"));
  EXPECT_EQ(p.metrics.at("released"), 1.0);
  // The latch held at most its release force; the robot pulled with its full 50 N through the
  // release (the pull is not clipped at the force where the latch lets go).
  EXPECT_NEAR(p.metrics.at("peak_detent_force_n"), 30.0, 0.5);
  EXPECT_NEAR(p.metrics.at("peak_pull_force_n"), 50.0, 2.0);
  EXPECT_GT(p.metrics.at("release_time_s"), 1.8);
  EXPECT_LT(p.contact_force_W_n.norm(), 1e-9);  // out of the socket: no force at all
  EXPECT_GT(p.metrics.at("peak_speed_after_release_mps"), 0.1);  // the recoil
}

TEST(UnplugTask, PullingOutAndCarryingToTheGoalSucceeds) {
  Scene scene;
  scene.drive(scene.seat() + Eigen::Vector3d(0, 0, 0.08), 1500, 0.3, 1.0);
  scene.drive(scene.goal(), 1000, 3.0, 4.0);
  const TaskProgress p = scene.task->progress();
  std::printf("carried to the goal: error %.4f m\n", p.goal_error_m);
  EXPECT_TRUE(p.success);
  EXPECT_TRUE(p.done);
  EXPECT_LT(p.goal_error_m, 0.01);
}

TEST(UnplugTask, CarryingItElsewhereOrNotPullingHardEnoughFails) {
  Scene scene;
  scene.drive(scene.seat() + Eigen::Vector3d(0, 0, 0.08), 1500, 0.3, 1.0);
  scene.drive(scene.goal() + Eigen::Vector3d(0.08, 0, 0), 1000, 3.0, 4.0);
  EXPECT_FALSE(scene.task->progress().success);
  EXPECT_NEAR(scene.task->progress().goal_error_m, 0.08, 0.01);

  Scene weak;  // 20 N never unplugs: the plug stays and the goal is never reached
  weak.drive(weak.goal(), 400, 2.0, 2.5);
  EXPECT_EQ(weak.task->progress().metrics.at("released"), 0.0);
  EXPECT_FALSE(weak.task->progress().success);
}

TEST(UnplugTask, ResetSeatsThePlugAndRearmsTheDetent) {
  Scene scene({{"release_force_n", 15.0}});
  scene.drive(scene.seat() + Eigen::Vector3d(0, 0, 0.1), 400, 0.1, 1.0);  // 20 N > 15 N
  ASSERT_EQ(scene.task->progress().metrics.at("released"), 1.0);
  scene.task->reset(scene.robot);
  EXPECT_LT((scene.robot.state().p_WE_m - scene.seat()).norm(), 1e-6);
  EXPECT_EQ(scene.task->progress().metrics.at("released"), 0.0);
  scene.drive(scene.seat(), 200, 0.1, 0.3);
  scene.drive(scene.seat() + Eigen::Vector3d(0, 0, 0.1), 200, 1.0, 1.5);  // 10 N < 15 N
  EXPECT_EQ(scene.task->progress().metrics.at("released"), 0.0);
  EXPECT_NEAR(scene.task->progress().metrics.at("peak_pull_force_n"), 10.0, 1.0);
}

TEST(UnplugTask, BadParametersAndNamesAreRejectedWithTheirValues) {
  EXPECT_THAT(
      [] {
        make_task("unplug", {{"release_force_n", -3.0}});
      },
      ::testing::ThrowsMessage<InvalidInput>(
          ::testing::HasSubstr("release_force_n must be in [1, 200], got -3")));
  EXPECT_THAT(
      [] {
        make_task("unplug", {{"release_N", 3.0}});
      },
      ::testing::ThrowsMessage<InvalidInput>(
          ::testing::HasSubstr("unknown parameter 'release_N'; known: release_force_n")));
  EXPECT_THAT([] { make_task("unplugg"); },
              ::testing::ThrowsMessage<InvalidInput>(
                  ::testing::HasSubstr("unknown task 'unplugg'; known: ")));
}

TEST(UnplugTask, IntentStartsAtTheSeatAndVariesPerDemonstration) {
  const auto task = make_task("unplug");
  const TaskIntent first = task->intent(0);
  EXPECT_NO_THROW(first.validate("unplug"));
  EXPECT_EQ(first.path.front().p_WE_m, task->intent(1).path.front().p_WE_m);
  EXPECT_EQ(first.goal_W_m, task->intent(2).goal_W_m);
  EXPECT_NE(task->intent(1).path[2].p_WE_m, first.path[2].p_WE_m);
  EXPECT_NE(task->intent(1).path[2].p_WE_m, task->intent(2).path[2].p_WE_m);
  EXPECT_EQ(task->intent(1).path[2].p_WE_m, make_task("unplug")->intent(1).path[2].p_WE_m);
  ASSERT_EQ(first.force_regions.size(), 1u);
  EXPECT_EQ(first.force_regions[0].force_n, 30.0);
}

}  // namespace
}  // namespace ilosa::tasks
