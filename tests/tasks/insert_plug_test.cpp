// insert-plug: the socket's contact law, and the task's success test on scripted impedance
// motions (an aligned insertion succeeds, one 5 mm off stops on the face, a weak push stalls at
// the detent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"
#include "tasks/insert_plug_task.hpp"
#include "tasks/task_registry.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::tasks {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// TCP kinematics with the tool pointing down and the plug's tip at `tip`.
control::BodyKinematics tip_at(const PlugSocketContact& s, const Eigen::Vector3d& tip,
                               const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  control::BodyKinematics k;
  k.X_WB.linear() = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0).toRotationMatrix();
  k.X_WB.translation() = tip + Eigen::Vector3d(0.0, 0.0, s.tip_offset_m);
  k.V_WB.head<3>() = v;
  return k;
}

TEST(InsertPlugSocket, TheFaceStopsAPlugOutsideTheToleranceAndTheHoleTakesOneInside) {
  const PlugSocketContact s;
  const Eigen::Vector3d axis(s.hole_xy_m.x(), s.hole_xy_m.y(), s.face_z_m);
  // 5 mm off, 0.2 mm into the face: held up by the face.
  const PlugContact off =
      evaluate_plug_contact(s, tip_at(s, axis + Eigen::Vector3d(0.005, 0.0, -2e-4)));
  EXPECT_TRUE(off.on_face);
  EXPECT_NEAR(off.face_force_n, s.face_stiffness_n_per_m * 2e-4, 1e-9);
  EXPECT_NEAR(off.total_force_W().z(), off.face_force_n, 1e-9);
  // 1.5 mm off (inside the 2 mm tolerance), 2 mm deep: in the hole, no face, no wall.
  const PlugContact in =
      evaluate_plug_contact(s, tip_at(s, axis + Eigen::Vector3d(0.0015, 0.0, -0.002)));
  EXPECT_TRUE(in.in_hole);
  EXPECT_FALSE(in.on_face);
  EXPECT_EQ(in.wall_force_n, 0.0);
  // 2.5 mm off, 10 mm deep: the wall pushes it back towards the axis.
  const PlugContact wall =
      evaluate_plug_contact(s, tip_at(s, axis + Eigen::Vector3d(0.0025, 0.0, -0.01)));
  EXPECT_TRUE(wall.in_hole);
  EXPECT_LT(wall.f_W_tip.x(), 0.0);
  EXPECT_NEAR(wall.wall_force_n, 2.0 * s.wall_stiffness_n_per_m * 5e-4, 1e-9);  // tip and mouth
  // The detent resists with insertion_force_n at a quarter of its width, and holds the plug in
  // at three quarters.
  const double quarter = s.detent_start_m + 0.25 * s.detent_width_m;
  EXPECT_NEAR(
      evaluate_plug_contact(s, tip_at(s, axis - Eigen::Vector3d(0, 0, quarter))).axial_force_n,
      s.insertion_force_n, 1e-9);
  const double three_quarters = s.detent_start_m + 0.75 * s.detent_width_m;
  EXPECT_NEAR(evaluate_plug_contact(s, tip_at(s, axis - Eigen::Vector3d(0, 0, three_quarters)))
                  .axial_force_n,
              -s.insertion_force_n, 1e-9);
  // Above the face nothing touches.
  const PlugContact free = evaluate_plug_contact(s, tip_at(s, axis + Eigen::Vector3d(0, 0, 1e-3)));
  EXPECT_FALSE(free.in_hole || free.on_face);
  EXPECT_TRUE(free.total_force_W().isZero());
}

TEST(InsertPlugSocket, APlugInTheHoleIsHeldAgainstTheLargestLateralForceOfTheController) {
  // The controller pushes sideways with at most K_max · Δ_lim = 2000 N/m · 4 cm = 80 N. The wall
  // must take that within less penetration than the depth at which the detent holds the plug
  // (4 mm), or the nearest-surface rule puts a pushed plug on the face: it would leave the hole
  // through the wall (a 20 kN/m wall needed 4 mm for 80 N, and plugs went 11 mm into the block).
  const PlugSocketContact s;
  const Eigen::Vector3d axis(s.hole_xy_m.x(), s.hole_xy_m.y(), s.face_z_m);
  const double penetration = 80.0 / s.wall_stiffness_n_per_m;
  EXPECT_LT(penetration, 1e-3);
  // 1 mm deep (inside the detent's lead), pushed against the wall with 80 N: still in the hole.
  const double depth = 1e-3;
  const PlugContact pushed = evaluate_plug_contact(
      s, tip_at(s, axis + Eigen::Vector3d(s.tolerance_m + penetration, 0.0, -depth)));
  EXPECT_TRUE(pushed.in_hole);
  EXPECT_FALSE(pushed.on_face);
  EXPECT_NEAR(pushed.f_W_tip.x(), -80.0, 1e-9);
}

TEST(InsertPlugTask, DefaultsAreValidAndTheIntentEndsAtFullDepth) {
  const InsertPlugTask task({});
  EXPECT_EQ(task.name(), "insert-plug");
  EXPECT_EQ(task.parameters().get("tolerance_m"), 0.002);
  const TaskIntent intent = task.intent(0);
  EXPECT_NO_THROW(intent.validate("insert-plug"));
  EXPECT_LT((intent.goal_W_m - task.tcp_at_depth(0.02)).norm(), 1e-12);
  EXPECT_LT((intent.path.front().p_WE_m - task.start_position()).norm(), 1e-12);
  EXPECT_NE(intent.force_region_at(task.tcp_at_depth(0.01)), nullptr);
  // The force is needed in the hole, all the way down, not on the face beside it.
  for (double depth = 0.0; depth <= 0.02; depth += 0.001) {
    EXPECT_NE(intent.force_region_at(task.tcp_at_depth(depth) + Eigen::Vector3d(0.002, 0, 0)),
              nullptr)
        << "depth " << depth;
  }
  EXPECT_EQ(intent.force_region_at(task.tcp_at_depth(0.0) + Eigen::Vector3d(0.006, 0, 0)), nullptr);
  EXPECT_EQ(intent.force_region_at(task.start_position()), nullptr);
  // Varied approaches: deterministic, same start and goal.
  const TaskIntent one = task.intent(1);
  EXPECT_EQ(one.position_at(1.5), InsertPlugTask({}).intent(1).position_at(1.5));
  EXPECT_GT((one.position_at(1.5) - intent.position_at(1.5)).norm(), 1e-4);
  EXPECT_EQ(one.path.back().p_WE_m, intent.path.back().p_WE_m);
}

TEST(InsertPlugTask, BadParametersNameTheKeyAndTheValue) {
  EXPECT_THAT(
      [] {
        InsertPlugTask({{"tolerance", 0.002}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("unknown parameter 'tolerance'")));
  EXPECT_THAT(
      [] {
        InsertPlugTask({{"tolerance_m", 0.0}});
      },
      ThrowsMessage<InvalidInput>(AllOf(HasSubstr("tolerance_m"), HasSubstr("got 0"))));
  EXPECT_THAT(
      [] {
        InsertPlugTask({{"start_height_m", 0.03}});
      },
      ThrowsMessage<InvalidInput>(
          AllOf(HasSubstr("start_height_m (0.0299"), HasSubstr("must be >= approach_height_m"))));
  EXPECT_THAT(
      [] {
        InsertPlugTask({{"hole_x_m", 0.75}, {"face_z_m", 0.6}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("start pose")));
}

TEST(InsertPlugTask, IsMadeByNameFromTheRegistry) {
  const std::unique_ptr<Task> task = make_task("insert-plug", {{"path_seed", 3.0}});
  EXPECT_EQ(task->name(), "insert-plug");
  EXPECT_EQ(task->parameters().get_int("path_seed"), 3);
  EXPECT_FALSE(task_parameter_specs("insert-plug").empty());
}

struct Insertion {
  TaskProgress progress;
  double real_time_factor = 0.0;
};

/// Follows the nominal intent with impedance commands, laterally shifted by `offset_x_m`, the
/// attractor running on 3 cm below the goal at the end, with stiffness `k_z` along z.
Insertion insert(double offset_x_m, double k_z) {
  InsertPlugTask task({});
  control::SimbodyPanda robot(task.robot_options());
  task.build_scene(robot);
  task.reset(robot);
  const TaskIntent intent = task.intent(0);
  control::ImpedanceCommand command = robot.command();
  command.stiffness.head<3>() << 1000.0, 1000.0, k_z;
  const double duration = intent.duration_s() + 1.0;
  const auto start = std::chrono::steady_clock::now();
  robot.run(duration, [&](const control::RobotState& s, control::Robot& r) {
    const double t = s.time_s;
    Eigen::Vector3d target = intent.position_at(t);
    // Past the hole's mouth the push continues 3 cm below the goal (the spring gives the force).
    const double descent_s = intent.path[3].time_s;
    const double w = std::clamp((t - descent_s) / (intent.duration_s() - descent_s), 0.0, 1.0);
    target.z() -= 0.03 * w;
    if (t > intent.path[2].time_s) target.x() += offset_x_m;
    command.p_WD = target;
    r.set_command(command);
    task.observe(s, robot);
  });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {task.progress(), duration / wall_s};
}

TEST(InsertPlugTask, AnAlignedInsertionReachesFullDepth) {
  const Insertion aligned = insert(0.0, 1000.0);
  const auto& m = aligned.progress.metrics;
  std::printf(
      "aligned: depth %.2f mm, max axial %.1f N, max wall %.1f N, force now (%.1f, %.1f, "
      "%.1f) N; real-time factor %.1f\n",
      1e3 * m.at("depth_m"), m.at("max_axial_force_n"), m.at("max_wall_force_n"),
      aligned.progress.contact_force_W_n.x(), aligned.progress.contact_force_W_n.y(),
      aligned.progress.contact_force_W_n.z(), aligned.real_time_factor);
  EXPECT_TRUE(aligned.progress.success);
  EXPECT_TRUE(aligned.progress.done);
  EXPECT_GE(m.at("depth_m"), 0.019);
  EXPECT_LT(aligned.progress.goal_error_m, 0.002);
  EXPECT_GT(aligned.progress.contact_force_W_n.z(), 10.0);  // the bottom holds the push
}

TEST(InsertPlugTask, FiveMillimetresOffStopsOnTheFace) {
  const Insertion off = insert(0.005, 1000.0);
  const auto& m = off.progress.metrics;
  std::printf("5 mm off: depth %.2f mm, face force %.1f N\n", 1e3 * m.at("depth_m"),
              m.at("max_face_force_n"));
  EXPECT_FALSE(off.progress.success);
  EXPECT_EQ(m.at("on_face"), 1.0);
  EXPECT_LT(m.at("max_depth_m"), 0.002);
  EXPECT_GT(m.at("max_face_force_n"), 20.0);
}

TEST(InsertPlugTask, AWeakPushStallsAtTheDetent) {
  // 3 cm at 200 N/m is 6 N, below the detent's 10 N.
  const Insertion weak = insert(0.0, 200.0);
  std::printf("weak push: depth %.2f mm\n", 1e3 * weak.progress.metrics.at("depth_m"));
  EXPECT_FALSE(weak.progress.success);
  EXPECT_LT(weak.progress.metrics.at("max_depth_m"), 0.2 * 0.02 + 0.4 * 0.02);
}

TEST(InsertPlugTask, AHardPushSlidingOnTheFaceDoesNotChatter) {
  // 2000 N/m pressing the plug 6 mm off the axis onto the face (~100 N) while the attractor
  // slides at 2 mm/s: the friction's regularisation keeps the explicit step from chattering
  // (without the cap on μ f_n / v_s the TCP shook at 2 cm/s).
  InsertPlugTask task({});
  // The contact's geometry is the subject, at forces above the 50 N at which the collision
  // reflex would stop the arm: thresholds out of reach, as a lab could configure them.
  control::SimbodyPandaOptions options = task.robot_options();
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  control::SimbodyPanda robot(options);
  task.build_scene(robot);
  task.reset(robot);
  control::ImpedanceCommand command = robot.command();
  command.stiffness.head<3>() << 2000.0, 2000.0, 2000.0;
  const Eigen::Vector3d start = robot.state().p_WE_m;
  const Eigen::Vector3d above = task.tcp_at_depth(-0.01) + Eigen::Vector3d(0.006, 0.0, 0.0);
  double max_speed = 0.0;
  robot.run(5.0, [&](const control::RobotState& s, control::Robot& r) {
    const double t = s.time_s;
    if (t < 2.0) {
      command.p_WD = start + (t / 2.0) * (above - start);
    } else if (t < 3.0) {
      command.p_WD = above - Eigen::Vector3d(0.0, 0.0, 0.08 * (t - 2.0));
    } else {
      command.p_WD = above + Eigen::Vector3d(0.0, 0.002 * (t - 3.0), -0.08);
    }
    r.set_command(command);
    task.observe(s, robot);
    if (t > 4.0) max_speed = std::max(max_speed, s.V_WE.head<3>().norm());
  });
  std::printf("hard push sliding on the face: face force %.0f N, max TCP speed %.1f mm/s\n",
              task.progress().metrics.at("max_face_force_n"), 1e3 * max_speed);
  EXPECT_EQ(task.progress().metrics.at("on_face"), 1.0);
  EXPECT_GT(task.progress().metrics.at("max_face_force_n"), 80.0);
  EXPECT_LT(max_speed, 0.005);
}

}  // namespace
}  // namespace ilosa::tasks
