// Contact only where the objects are: probes that sweep the plug's tip and the pad through
// grids around and beyond each task's objects (zero force outside their geometry), the
// insertion socket's bottom under the hardest push, a plug that misses the block landing on the
// table, and the insertion's success test on a seated, a bounced and a thrown-in plug.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tasks/insert_plug_task.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/unplug_socket.hpp"
#include "tasks/wipe_board_contact.hpp"
#include "tasks/wipe_board_task.hpp"
#include "test_support/collision_thresholds.hpp"

namespace ilosa::tasks {
namespace {

const Eigen::Quaterniond kToolDown(0.0, 1.0, 0.0, 0.0);

/// TCP kinematics, tool pointing down, with a point `offset_m` beyond the TCP at `p`.
control::BodyKinematics tcp_with_point_at(const Eigen::Vector3d& p, double offset_m,
                                          const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  control::BodyKinematics k;
  k.X_WB.linear() = kToolDown.toRotationMatrix();
  k.X_WB.translation() = p + Eigen::Vector3d(0.0, 0.0, offset_m);
  k.V_WB.head<3>() = v;
  return k;
}

TEST(SceneContact, TheInsertionSocketPushesOnlyInsideItsBlock) {
  const PlugSocketContact s;
  const Eigen::Vector3d v(0.05, -0.03, -0.1);
  int inside = 0;
  for (double x = -0.3; x <= 0.3; x += 0.005)
    for (double z = -0.2; z <= 0.05; z += 0.005) {
      const Eigen::Vector3d tip(s.hole_xy_m.x() + x, s.hole_xy_m.y() + 0.3 * x, s.face_z_m + z);
      const PlugContact c = evaluate_plug_contact(s, tcp_with_point_at(tip, s.tip_offset_m, v));
      const Eigen::Vector2d r = tip.head<2>() - s.hole_xy_m;
      const bool in_block =
          z < 0.0 && std::max(std::abs(r.x()), std::abs(r.y())) <= s.block_half_size_m;
      if (!in_block) {
        EXPECT_TRUE(c.total_force_W().isZero()) << "tip off by " << x << ", " << z;
        EXPECT_FALSE(c.in_hole || c.on_face || c.on_side);
      } else {
        ++inside;
      }
    }
  EXPECT_GT(inside, 20);
}

TEST(SceneContact, APlugBesideTheHoleDeepInTheBlockIsPushedOutThroughTheSideNotIntoTheHole) {
  // 3.9 cm off the axis and 5 cm below the face: 1 mm inside the block's side. It is not in the
  // hole (the audit's thrown-in plugs: the hole's wall fired with 4500-7900 N from there).
  const PlugSocketContact s;
  const Eigen::Vector3d tip(s.hole_xy_m.x() + 0.039, s.hole_xy_m.y(), s.face_z_m - 0.05);
  const PlugContact c = evaluate_plug_contact(s, tcp_with_point_at(tip, s.tip_offset_m));
  EXPECT_FALSE(c.in_hole);
  EXPECT_TRUE(c.on_side);
  EXPECT_NEAR(c.total_force_W().x(), s.wall_stiffness_n_per_m * 0.001, 1e-6);
  EXPECT_NEAR(c.total_force_W().z(), 0.0, 1e-12);
}

TEST(SceneContact, TheUnplugSocketHoldsOnlyAPlugInItsHole) {
  UnplugSocket s;
  const Eigen::Vector3d v(0.1, 0.05, 0.02);
  // A sweep of the TCP from 0.3 m beside the socket to 1.3 m away and from the table to 0.4 m.
  for (double x = -1.3; x <= 0.3; x += 0.01)
    for (double z = 0.05; z <= 0.4; z += 0.01) {
      const Eigen::Vector3d tcp = s.seat_W_m + Eigen::Vector3d(x, 0.5 * x, 0.0);
      control::BodyKinematics k = tcp_with_point_at(tcp, 0.0, v);
      k.X_WB.translation().z() = z;
      DetentLatch latch;
      latch.released = true;
      const UnplugContact c = evaluate_unplug_contact(s, k, &latch, 0.0);
      const Eigen::Vector2d r = c.p_W_tip.head<2>() - s.seat_W_m.head<2>();
      const bool in_block = c.p_W_tip.z() < s.seat_W_m.z() &&
                            std::max(std::abs(r.x()), std::abs(r.y())) <= s.block_half_size_m;
      if (!in_block) {
        EXPECT_TRUE(c.f_W.isZero()) << "TCP " << x << " off, z " << z << ": " << c.f_W.transpose();
      }
    }
  // Seated and latched: the detent holds the pull, the lateral spring centres it.
  DetentLatch latch;
  control::BodyKinematics seated =
      tcp_with_point_at(s.seat_W_m + Eigen::Vector3d(0.001, 0, 0.002), 0.0);
  const UnplugContact held = evaluate_unplug_contact(s, seated, &latch, 0.0);
  EXPECT_TRUE(held.in_hole);
  EXPECT_FALSE(latch.released);
  EXPECT_NEAR(held.f_W.z(), -s.detent_stiffness_n_per_m * 0.002, 1e-9);
  EXPECT_NEAR(held.f_W.x(), -s.lateral_stiffness_n_per_m * 0.001, 1e-9);
  // 17 cm off the socket below its face: nothing (the audit found 346 N there).
  const UnplugContact far = evaluate_unplug_contact(
      s, tcp_with_point_at(s.seat_W_m + Eigen::Vector3d(0.0, 0.17, -0.05), 0.0), &latch, 0.0);
  EXPECT_TRUE(far.f_W.isZero());
}

TEST(SceneContact, TheBoardPushesOnlyInsideItsSlab) {
  const SpongeBoardContact b;
  const Eigen::Vector3d v(0.05, 0.02, -0.05);
  for (double x = -0.4; x <= 0.4; x += 0.01)
    for (double z = -0.2; z <= 0.05; z += 0.005) {
      const Eigen::Vector3d pad(b.board_center_xy_m.x() + x, b.board_center_xy_m.y() + 0.5 * x,
                                b.surface_z_m + z);
      const PadContact c = evaluate_pad_contact(b, tcp_with_point_at(pad, b.pad_offset_m, v));
      const Eigen::Vector2d r = pad.head<2>() - b.board_center_xy_m;
      const bool in_slab = z < 0.0 && z > -b.thickness_m &&
                           std::abs(r.x()) <= b.board_half_size_m.x() &&
                           std::abs(r.y()) <= b.board_half_size_m.y();
      if (!in_slab) {
        EXPECT_TRUE(c.f_W.isZero()) << "pad off by " << x << ", " << z;
      }
    }
  // 15 cm under the board's surface (below the slab): nothing pushes the pad up.
  const Eigen::Vector3d under(b.board_center_xy_m.x(), b.board_center_xy_m.y(),
                              b.surface_z_m - 0.15);
  EXPECT_TRUE(evaluate_pad_contact(b, tcp_with_point_at(under, b.pad_offset_m)).f_W.isZero());
}

TEST(SceneContact, TheShelfStopsTheHandsSideNotOnlyASphereOnTheToolsAxis) {
  // The TCP led 3 cm above the board (the pad 1 cm clear of it) to 9.5 cm short of the shelf's
  // near face: the hand's side (7 cm along the fingers, which point along y; radius 3 cm) reaches
  // 5 mm into the shelf, the gripper's body on the tool's axis stays 4.5 cm clear of it.
  WipeBoardTask task({{"obstacle", 1.0}});
  control::SimbodyPanda robot(task.robot_options());
  task.build_scene(robot);
  task.reset(robot);
  const control::ObstacleBox& shelf = task.obstacle();
  const Eigen::Vector3d from = robot.state().p_WE_m;
  const Eigen::Vector3d to(from.x(), shelf.min_W_m.y() - 0.095, task.contact().surface_z_m + 0.03);
  control::ImpedanceCommand command = robot.command();
  command.stiffness.head<3>().setConstant(1000.0);
  robot.run(3.0, [&](const control::RobotState& s, control::Robot& r) {
    command.p_WD = from + std::min(1.0, s.time_s / 2.0) * (to - from);
    r.set_command(command);
    task.observe(s, robot);
  });
  const TaskProgress p = task.progress();
  std::printf("hand's side against the shelf: %g hit(s), max %.2f N, TCP %.1f mm short\n",
              p.metrics.at("obstacle_hits"), p.metrics.at("obstacle_max_force_n"),
              1e3 * (to.y() - robot.state().p_WE_m.y()));
  EXPECT_FALSE(robot.reflex());
  EXPECT_EQ(p.metrics.at("obstacle_hit"), 1.0);
  EXPECT_GT(p.metrics.at("obstacle_max_force_n"), 2.0);
  EXPECT_LT(p.contact_force_W_n.y(), -2.0);             // the shelf pushes the hand back
  EXPECT_GT(to.y() - robot.state().p_WE_m.y(), 0.002);  // held off: the TCP stops short
  EXPECT_EQ(p.metrics.at("max_normal_force_n"), 0.0);   // the pad never touched the board
}

TEST(SceneContact, TheHardestPressCompressesTheSpongeAndNeverPushesThePadThroughTheBoard) {
  // The pad pressed ever deeper into the board's top at rest: the board's force on it grows
  // monotonically and upwards up to the largest push of the arm (5000 N/m × 5 cm of clipped
  // error = 250 N), which it meets at the sponge's thickness plus the backing's stated
  // compliance, inside the board.
  const SpongeBoardContact b;
  const double largest_n = 250.0;
  const double bound_m =
      b.sponge_thickness_m +
      (largest_n - b.stiffness_n_per_m * b.sponge_thickness_m) / b.backing_stiffness_n_per_m;
  double previous = 0.0, depth_at_largest = -1.0;
  for (double d = 1e-4; d <= bound_m + 0.001; d += 1e-4) {
    const Eigen::Vector3d pad(b.board_center_xy_m.x(), b.board_center_xy_m.y(), b.surface_z_m - d);
    const PadContact c = evaluate_pad_contact(b, tcp_with_point_at(pad, b.pad_offset_m));
    ASSERT_TRUE(c.in_contact) << "pad " << 1e3 * d << " mm deep";
    EXPECT_GE(c.f_W.z(), previous) << "pad " << 1e3 * d << " mm deep";
    previous = c.f_W.z();
    if (depth_at_largest < 0.0 && c.f_W.z() >= largest_n) depth_at_largest = d;
  }
  std::printf("hardest press: %.0f N at %.2f mm (bound %.2f mm, board %.0f mm thick)\n", largest_n,
              1e3 * depth_at_largest, 1e3 * bound_m, 1e3 * b.thickness_m);
  EXPECT_GT(depth_at_largest, 0.0);
  EXPECT_LE(depth_at_largest, bound_m + 1e-4);
  EXPECT_LT(bound_m, 0.5 * b.thickness_m);
}

/// Drives the insertion task's TCP with impedance commands to `target` (tool down) from its
/// start, stiffness k; returns the task's progress and the lowest tip height.
struct Drive {
  TaskProgress progress;
  double lowest_tip_z = 1e9;
  double max_depth_m = 0.0;
  double final_tip_z = 0.0;
};

Drive drive_insertion(const std::function<Eigen::Vector3d(double)>& target, double k,
                      double seconds) {
  InsertPlugTask task({});
  // The contact's geometry is the subject, at forces above the 50 N at which the collision
  // reflex would stop the arm: thresholds out of reach, as a lab could configure them.
  control::SimbodyPandaOptions options = task.robot_options();
  ilosa::testing::raise_collision_thresholds_out_of_reach(options);
  control::SimbodyPanda robot(options);
  task.build_scene(robot);
  task.reset(robot);
  control::ImpedanceCommand command = robot.command();
  command.stiffness.head<3>().setConstant(k);
  Drive out;
  const double tip = task.parameters().get("tip_offset_m");
  robot.run(seconds, [&](const control::RobotState& s, control::Robot& r) {
    command.p_WD = target(s.time_s);
    r.set_command(command);
    task.observe(s, robot);
    out.lowest_tip_z =
        std::min(out.lowest_tip_z, (s.p_WE_m + s.Q_WE * Eigen::Vector3d(0, 0, tip)).z());
    out.max_depth_m = std::max(out.max_depth_m, task.progress().metrics.at("depth_m"));
  });
  EXPECT_FALSE(robot.reflex()) << robot.reflex()->limit;
  out.progress = task.progress();
  out.final_tip_z = (robot.state().p_WE_m + robot.state().Q_WE * Eigen::Vector3d(0, 0, tip)).z();
  return out;
}

TEST(SceneContact, APlugThatMissesTheBlockLandsOnTheTableBesideIt) {
  const InsertPlugTask reference({});
  const Eigen::Vector3d start = reference.intent(0).path.front().p_WE_m;
  const Eigen::Vector3d beside(0.45 + 0.12, 0.0, -0.1);  // 12 cm beside the hole, below the table
  const Drive d = drive_insertion(
      [&](double t) {
        const double w = std::clamp(t / 4.0, 0.0, 1.0);
        return Eigen::Vector3d((1 - w) * start + w * beside);
      },
      1000.0, 6.0);
  std::printf("missed block: lowest tip centre %.4f m, at the end %.4f m, success %d\n",
              d.lowest_tip_z, d.final_tip_z, d.progress.success);
  EXPECT_FALSE(d.progress.success);
  // The tip's 5 mm sphere rests on the table (z = 0) within the table's 1 mm compliance; the
  // impact of the descent sinks it less than its radius.
  EXPECT_GT(d.final_tip_z, 0.004);
  EXPECT_LT(d.final_tip_z, 0.005);
  EXPECT_GT(d.lowest_tip_z, 0.0);
  EXPECT_TRUE(d.progress.contact_force_W_n.isZero());  // the socket does not reach there
}

TEST(SceneContact, TheHardestPushNeverTakesThePlugPastTheBottomByMoreThanItsCompliance) {
  // Aligned over the hole, then the attractor 5 cm below the seated position at 2000 N/m: the
  // clipped error pushes with 100 N (the most the arm holds along the tool, docs/tasks.md).
  const InsertPlugTask reference({});
  const TaskIntent intent = reference.intent(0);
  const Eigen::Vector3d goal = intent.goal_W_m;
  const Drive d = drive_insertion(
      [&](double t) {
        Eigen::Vector3d p = intent.position_at(t);
        if (t > intent.path[3].time_s) p.z() = std::max(goal.z() - 0.05, p.z() - 0.05);
        return p;
      },
      2000.0, intent.duration_s() + 2.0);
  const double depth = reference.parameters().get("depth_m");
  const double compliance = 100.0 / PlugSocketContact{}.bottom_stiffness_n_per_m;  // 0.5 mm
  std::printf("hardest push: max depth %.2f mm (hole %.1f mm, stated compliance %.2f mm)\n",
              1e3 * d.max_depth_m, 1e3 * depth, 1e3 * compliance);
  EXPECT_GT(d.max_depth_m, depth);                     // it did reach the bottom
  EXPECT_LE(d.max_depth_m, depth + 2.0 * compliance);  // stated: 1 mm with the impact
}

/// The task's view of one state: the plug's tip at `tip` (W), tool tilted by `tilt_rad` about x,
/// TCP speed `v`.
control::RobotState state_with_tip(const InsertPlugTask& task, const Eigen::Vector3d& tip,
                                   double tilt_rad, const Eigen::Vector3d& v, double t) {
  control::RobotState s;
  s.time_s = t;
  s.Q_WE = Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()) * kToolDown;
  s.p_WE_m = tip - s.Q_WE * Eigen::Vector3d(0, 0, task.parameters().get("tip_offset_m"));
  s.V_WE.head<3>() = v;
  return s;
}

TEST(SceneContact, InsertionSucceedsOnlySeatedUprightAtRestAndWithoutAThrow) {
  InsertPlugTask task({});
  control::SimbodyPanda robot(task.robot_options());
  task.build_scene(robot);
  const PlugSocketContact s;
  const double depth = task.parameters().get("depth_m");
  const Eigen::Vector3d bottom(s.hole_xy_m.x(), s.hole_xy_m.y(), s.face_z_m - depth);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  auto outcome = [&](const std::vector<control::RobotState>& states) {
    task.reset(robot);
    for (const auto& st : states) task.observe(st, robot);
    return task.progress().success;
  };
  const double t0 = robot.state().time_s;
  EXPECT_TRUE(outcome({state_with_tip(task, bottom, 0.0, zero, t0)}));
  // Bounced 4.5 mm past the bottom (depth 2.45 cm in a 2.0 cm socket): not seated.
  EXPECT_FALSE(
      outcome({state_with_tip(task, bottom - Eigen::Vector3d(0, 0, 0.0045), 0.0, zero, t0)}));
  // Seated but still moving, or tilted 10 degrees: not yet / not seated.
  EXPECT_FALSE(outcome({state_with_tip(task, bottom, 0.0, Eigen::Vector3d(0, 0, -0.05), t0)}));
  EXPECT_FALSE(outcome({state_with_tip(task, bottom, 0.175, zero, t0)}));
  // Thrown in: it hit the bottom at 1 m/s (the bottom's damper pushes back with ~1.2 kN) and
  // then lay still at full depth: the force was beyond what a Panda insertion may apply.
  const Eigen::Vector3d in_bottom = bottom - Eigen::Vector3d(0, 0, 0.0005);
  EXPECT_FALSE(outcome({state_with_tip(task, in_bottom, 0.0, Eigen::Vector3d(0, 0, -1.0), t0),
                        state_with_tip(task, bottom, 0.0, zero, t0 + 0.01)}));
}

}  // namespace
}  // namespace ilosa::tasks
