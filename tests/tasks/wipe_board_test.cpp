// wipe-board: the pad–board contact, the loop bookkeeping, and the task's success test on
// scripted impedance motions (a loop pressing over the area wipes it, one hovering does not;
// the obstacle variant reports a hit of the wide loop and none of its flattened intent).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/wipe_board_task.hpp"

namespace ilosa::tasks {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTwoPi = 6.283185307179586;

control::BodyKinematics tcp_at(const Eigen::Vector3d& p,
                               const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  control::BodyKinematics k;
  k.X_WB.translation() = p;
  k.X_WB.linear() = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0).toRotationMatrix();  // tool down
  k.V_WB.head<3>() = v;
  return k;
}

TEST(WipeBoardContact, PressesLikeTheSpongeAndRubsAgainstTheMotion) {
  SpongeBoardContact c;
  const double z_touch = c.surface_z_m + c.pad_offset_m;
  const PadContact above = evaluate_pad_contact(c, tcp_at({0.45, 0.0, z_touch + 1e-3}));
  EXPECT_FALSE(above.in_contact);
  EXPECT_EQ(above.normal_force_n, 0.0);
  const Eigen::Vector3d slide(0.1, 0.0, 0.0);
  const PadContact pressed = evaluate_pad_contact(c, tcp_at({0.45, 0.0, z_touch - 2e-3}, slide));
  EXPECT_NEAR(pressed.normal_force_n, c.stiffness_n_per_m * 2e-3, 1e-9);
  // Friction opposes the sliding at μ f_n (regularised: v = 10 v_s gives 99.5 %).
  EXPECT_NEAR(pressed.f_W.x(),
              -c.friction_coefficient * pressed.normal_force_n * 0.1 /
                  std::hypot(0.1, c.slip_speed_m_per_s),
              1e-9);
  EXPECT_NEAR(pressed.p_W_contact.z(), c.surface_z_m, 1e-12);
  // Off the board's edge there is no board.
  EXPECT_FALSE(evaluate_pad_contact(c, tcp_at({0.45, 0.3, z_touch - 2e-3})).in_contact);
  // Lifting fast: the damper may not pull the pad down.
  const PadContact lifting =
      evaluate_pad_contact(c, tcp_at({0.45, 0.0, z_touch - 1e-4}, {0.0, 0.0, 1.0}));
  EXPECT_GE(lifting.normal_force_n, 0.0);
  EXPECT_EQ(lifting.f_W.z(), lifting.normal_force_n);
}

TEST(WipeBoardLoops, ALoopWipesOnlyTheCellsUnderThePadWhileItPresses) {
  WipeLoopTracker::Options options;  // 6 × 3 cells of 2 cm around (0.45, 0)
  WipeLoopTracker tracker(options);
  EXPECT_EQ(options.area.cell_count(), 18);
  const auto run_loop = [&](double t0, double z, bool press_all) {
    for (int i = 0; i <= 201; ++i) {  // one sample past the turn
      const double phase = kTwoPi * i / 200.0;
      PadContact c;
      c.p_W_pad = Eigen::Vector3d(0.45 + 0.045 * std::cos(phase), 0.018 * std::sin(phase), 0.25);
      c.p_W_contact = c.p_W_pad;
      // Pressing on the +x half only unless press_all: the cells at x = −5 cm stay > 3 cm
      // from every pressing sample.
      c.normal_force_n = (press_all || std::cos(phase) > 0.0) ? 8.0 : 1.0;
      c.in_contact = true;
      tracker.add(t0 + 0.02 * i, c.p_W_pad + Eigen::Vector3d(0, 0, z), c);
    }
  };
  run_loop(0.0, 0.02, true);
  ASSERT_EQ(tracker.loops().size(), 1u);
  EXPECT_TRUE(tracker.loops()[0].task_loop);
  EXPECT_TRUE(tracker.loops()[0].wiped);
  EXPECT_NEAR(tracker.loops()[0].end_s, 4.0, 0.02 + 1e-9);
  EXPECT_NEAR(tracker.loops()[0].mean_normal_force_n, 8.0, 1e-9);
  EXPECT_TRUE(std::isnan(tracker.consistency_m()));  // one wiped loop: nothing to compare
  run_loop(4.04, 0.021, false);  // 1 mm higher, half pressed: a turn, not a task loop
  ASSERT_EQ(tracker.loops().size(), 2u);
  EXPECT_FALSE(tracker.loops()[1].task_loop);
  EXPECT_FALSE(tracker.loops()[1].wiped);
  EXPECT_NEAR(tracker.loops()[1].pressing_fraction, 0.5, 0.02);
  // Over time: half the samples at 8 N, half at 1 N.
  EXPECT_NEAR(tracker.loops()[1].mean_normal_force_n, 4.5, 0.1);
  EXPECT_GT(tracker.loops()[1].cells_wiped, 0);
  EXPECT_LT(tracker.loops()[1].cells_wiped, 18);
  EXPECT_EQ(tracker.wiped_loops(), 1);
  EXPECT_EQ(tracker.task_loops(), 1);
  EXPECT_TRUE(std::isnan(tracker.consistency_m()));  // the half-pressed turn is not compared
  run_loop(8.08, 0.021, true);  // 1 mm higher than the first, pressed all round
  ASSERT_EQ(tracker.loops().size(), 3u);
  EXPECT_TRUE(tracker.loops()[2].wiped);
  // The wiped loops' RMSE is 1 mm (to 1 %: the samples that bracket a loop's start belong to
  // the loop before).
  EXPECT_NEAR(tracker.consistency_m(), 1e-3, 1e-5);
}

// Circles about a point of the area that is not its centre: turns about the motion's own
// centre, but the phase about the board's loop centre only swings back and forth.
TEST(WipeBoardLoops, ASelfCentredSpiralOffTheLoopCentreIsNoTaskLoop) {
  WipeLoopTracker tracker(WipeLoopTracker::Options{});
  for (int i = 0; i <= 2000; ++i) {
    const double phase = kTwoPi * i / 100.0;  // 20 turns of its own
    const double r = 0.005 + 0.005 * i / 2000.0;
    PadContact c;
    c.p_W_pad = Eigen::Vector3d(0.48 + r * std::cos(phase), 0.01 + r * std::sin(phase), 0.25);
    c.p_W_contact = c.p_W_pad;
    c.normal_force_n = 8.0;
    c.in_contact = true;
    tracker.add(0.01 * i, c.p_W_pad, c);
  }
  EXPECT_TRUE(tracker.started());
  EXPECT_EQ(tracker.loops().size(), 0u);
  EXPECT_EQ(tracker.task_loops(), 0);
}

TEST(WipeBoardLoops, NothingCountsBeforeThePadFirstPressesInsideTheArea) {
  WipeLoopTracker tracker(WipeLoopTracker::Options{});
  for (int i = 0; i <= 400; ++i) {
    const double phase = kTwoPi * i / 100.0;
    PadContact c;
    c.p_W_pad = Eigen::Vector3d(0.45 + 0.045 * std::cos(phase), 0.018 * std::sin(phase), 0.25);
    c.normal_force_n = 4.9;  // below F_min = 5 N: hovering or a light touch
    tracker.add(0.01 * i, c.p_W_pad, c);
  }
  EXPECT_FALSE(tracker.started());
  EXPECT_TRUE(tracker.loops().empty());
}

TEST(WipeBoardTask, DefaultsAreValidAndTheIntentLoopsOverTheArea) {
  const WipeBoardTask task({});
  EXPECT_EQ(task.name(), "wipe-board");
  EXPECT_EQ(task.parameters().get("min_force_n"), 5.0);
  const TaskIntent intent = task.intent(0);
  EXPECT_NO_THROW(intent.validate("wipe-board"));
  EXPECT_EQ(intent.loops, 5);
  EXPECT_LT((intent.path.front().p_WE_m - task.start_position()).norm(), 1e-12);
  EXPECT_NEAR(intent.duration_s(), 1.5 + (5 + 1.0 / 9.0) * 4.0, 1e-9);  // 40° past the fifth turn
  ASSERT_EQ(intent.force_regions.size(), 1u);
  EXPECT_EQ(intent.force_regions[0].direction_W, -Eigen::Vector3d::UnitZ());
  EXPECT_NE(intent.force_region_at(intent.position_at(5.0)), nullptr);
  // Varied demonstrations: deterministic per index, different from the nominal one.
  const Eigen::Vector3d p1 = task.intent(1).position_at(4.0);
  EXPECT_EQ(p1, WipeBoardTask({}).intent(1).position_at(4.0));
  EXPECT_GT((p1 - intent.position_at(4.0)).norm(), 1e-4);
  EXPECT_GT((task.intent(2).position_at(4.0) - p1).norm(), 1e-4);
}

TEST(WipeBoardTask, BadParametersNameTheKeyAndTheValue) {
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"min_force", 5.0}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("unknown parameter 'min_force'")));
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"min_force_n", -1.0}});
      },
      ThrowsMessage<InvalidInput>(AllOf(HasSubstr("min_force_n"), HasSubstr("-1"))));
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"loops", 2.5}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("loops must be a whole number, got 2.5")));
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"press_force_n", 4.0}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("press_force_n (4) must be >= min_force_n")));
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"loop_semi_axis_y_m", 0.05}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("wipes only")));
  EXPECT_THAT(
      [] {
        WipeBoardTask({{"obstacle", 1.0}, {"obstacle_offset_y_m", 0.04}});
      },
      ThrowsMessage<InvalidInput>(HasSubstr("leaves no room for a loop")));
}

TEST(WipeBoardTask, IsMadeByNameFromTheRegistry) {
  const std::unique_ptr<Task> task = make_task("wipe-board", {{"path_seed", 3.0}});
  EXPECT_EQ(task->name(), "wipe-board");
  EXPECT_EQ(task->parameters().get_int("path_seed"), 3);
  EXPECT_FALSE(task_parameter_specs("wipe-board").empty());
}

struct Episode {
  TaskProgress progress;
  double max_normal_force_n = 0.0;
  double mean_normal_force_n = 0.0;
  double real_time_factor = 0.0;
};

/// Drives the robot with impedance commands along the nominal loop (semi-axis y given), the
/// attractor `press_depth_m` below the intent's TCP height while looping.
Episode run_loops(const ParameterMap& parameters, double semi_axis_y_m, double press_depth_m) {
  WipeBoardTask task(parameters);
  control::SimbodyPanda robot(task.robot_options());
  task.build_scene(robot);
  task.reset(robot);
  const TaskIntent intent = task.intent(0);
  const double approach_s = task.parameters().get("approach_duration_s");
  const double period_s = task.parameters().get("loop_period_s");
  const Eigen::Vector2d c(task.parameters().get("board_center_x_m"),
                          task.parameters().get("board_center_y_m"));
  const double a = task.loop_semi_axes_m().x();
  const double z = intent.path.back().p_WE_m.z();
  control::ImpedanceCommand command = robot.command();
  Episode out;
  double force_sum = 0.0;
  int samples = 0;
  const double duration = intent.duration_s() + 0.6;
  const auto start = std::chrono::steady_clock::now();
  robot.run(duration, [&](const control::RobotState& s, control::Robot& r) {
    const double t = s.time_s;
    const Eigen::Vector3d above = task.start_position();
    if (t < approach_s) {
      const double w = t / approach_s;
      command.p_WD = above + w * (Eigen::Vector3d(c.x() + a, c.y(), z - press_depth_m) - above);
    } else {
      const double phase = kTwoPi * (t - approach_s) / period_s;
      command.p_WD = Eigen::Vector3d(c.x() + a * std::cos(phase),
                                     c.y() + semi_axis_y_m * std::sin(phase), z - press_depth_m);
    }
    r.set_command(command);
    task.observe(s, robot);
    const double f = task.progress().metrics.at("normal_force_n");
    if (t > approach_s + 0.5) {
      force_sum += f;
      ++samples;
      out.max_normal_force_n = std::max(out.max_normal_force_n, f);
    }
  });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.progress = task.progress();
  out.mean_normal_force_n = samples > 0 ? force_sum / samples : 0.0;
  out.real_time_factor = duration / wall_s;
  return out;
}

TEST(WipeBoardTask, ALoopPressingOverTheAreaWipesItAndAHoveringOneDoesNot) {
  const ParameterMap two_loops = {{"loops", 2.0}, {"loop_period_s", 3.0}};
  const double b = WipeBoardTask(two_loops).loop_semi_axes_m().y();
  const Episode pressing = run_loops(two_loops, b, 0.03);
  const auto& m = pressing.progress.metrics;
  std::printf(
      "pressing 3 cm: normal force mean %.2f N, max %.2f N; loops %g wiped %g, "
      "consistency %.2f mm; real-time factor %.1f\n",
      pressing.mean_normal_force_n, pressing.max_normal_force_n, m.at("loops_completed"),
      m.at("loops_wiped"), 1e3 * m.at("consistency_m"), pressing.real_time_factor);
  EXPECT_TRUE(pressing.progress.success);
  EXPECT_TRUE(pressing.progress.done);
  EXPECT_EQ(m.at("loops_wiped"), 2.0);
  EXPECT_GT(pressing.mean_normal_force_n, 5.0);
  EXPECT_LT(m.at("consistency_m"), 0.003);
  EXPECT_GT(m.at("loop_1_end_s"), m.at("loop_1_start_s"));
  EXPECT_GT(pressing.progress.contact_force_W_n.z(), 5.0);

  EXPECT_NEAR(m.at("max_contact_force_n"), pressing.max_normal_force_n, 3.0);  // + friction

  // The same wipe with a force bound below its ~18 N: wiped loops, no success (a wipe pressing
  // harder than the bound, the Panda's 250 N by default, is not one the robot can do).
  ParameterMap bounded = two_loops;
  bounded["max_contact_force_n"] = 10.0;
  const Episode too_hard = run_loops(bounded, b, 0.03);
  EXPECT_EQ(too_hard.progress.metrics.at("loops_wiped"), 2.0);
  EXPECT_GT(too_hard.progress.metrics.at("max_contact_force_n"), 10.0);
  EXPECT_FALSE(too_hard.progress.success);

  const Episode hovering = run_loops(two_loops, b, -0.01);  // 1 cm above the board
  EXPECT_FALSE(hovering.progress.success);
  EXPECT_EQ(hovering.progress.metrics.at("loops_completed"), 0.0);
  EXPECT_EQ(hovering.max_normal_force_n, 0.0);
}

TEST(WipeBoardTask, TheObstacleIsHitByTheWideLoopAndAvoidedByTheFlattenedIntent) {
  const ParameterMap with_obstacle = {{"loops", 1.0}, {"loop_period_s", 3.0}, {"obstacle", 1.0}};
  const WipeBoardTask task(with_obstacle);
  ASSERT_TRUE(task.has_obstacle());
  const double wide = WipeBoardTask({}).loop_semi_axes_m().y();
  const double flat = task.loop_semi_axes_m().y();
  EXPECT_LT(flat, wide);
  const Episode hit = run_loops(with_obstacle, wide, 0.03);
  std::printf(
      "obstacle: wide loop (b = %.1f mm) hits %g times, max %.1f N; flattened b = %.1f mm\n",
      1e3 * wide, hit.progress.metrics.at("obstacle_hits"),
      hit.progress.metrics.at("obstacle_max_force_n"), 1e3 * flat);
  EXPECT_EQ(hit.progress.metrics.at("obstacle_hit"), 1.0);
  EXPECT_GT(hit.progress.metrics.at("obstacle_max_force_n"), 1.0);
  const Episode clear = run_loops(with_obstacle, flat, 0.03);
  EXPECT_EQ(clear.progress.metrics.at("obstacle_hit"), 0.0);
  EXPECT_TRUE(clear.progress.success);
}

}  // namespace
}  // namespace ilosa::tasks
