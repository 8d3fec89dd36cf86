// The scripted teacher: a kinesthetic demonstration of the unplug task pulls the plug out and
// reaches the goal, recordings and inputs are reproducible per seed and differ across seeds, and
// the corrections follow the person's model (delay, patience, dead-band, goal button).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "common/errors.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/teacher.hpp"

namespace ilosa::tasks {
namespace {

using control::RobotState;
using control::SimbodyPanda;

struct Demonstrated {
  DemonstrationRecording recording;
  TaskProgress progress;
};

// The expert's demonstration `index` of task `name` on a fresh robot and scene, and the task's
// progress at its end.
Demonstrated demonstrate(const std::string& name, const ParameterMap& parameters,
                         std::uint64_t seed, int index) {
  const auto task = make_task(name, parameters);
  SimbodyPanda robot(task->robot_options());
  task->build_scene(robot);
  task->reset(robot);
  ScriptedTeacher teacher(*task, teacher_profile("expert"), seed);
  Demonstrated out;
  out.recording = teacher.demonstrate(robot, index);
  task->observe(robot.state(), robot);
  out.progress = task->progress();
  return out;
}

Demonstrated demonstrate_unplug(std::uint64_t seed, int index) {
  return demonstrate("unplug", {{"duration_s", 3.0}}, seed, index);
}

TEST(ScriptedTeacher, DemonstrationUnplugsAndEndsAtTheGoalRecordedAt10Hz) {
  const Demonstrated demo = demonstrate_unplug(3, 0);
  const DemonstrationRecording& r = demo.recording;
  std::printf("demonstration: %ld samples over %.1f s, goal error %.4f m, peak pull %.1f N\n",
              static_cast<long>(r.time_s.size()), r.duration_s(), demo.progress.goal_error_m,
              demo.progress.metrics.at("peak_pull_force_n"));
  ASSERT_GT(r.time_s.size(), 30);
  EXPECT_EQ(r.time_s(0), 0.0);
  for (Eigen::Index i = 1; i < r.time_s.size(); ++i) {
    EXPECT_NEAR(r.time_s(i) - r.time_s(i - 1), 0.1, 1e-9);
  }
  EXPECT_EQ(r.positions_m.cols(), 3);
  EXPECT_EQ(r.orientations.cols(), 4);
  EXPECT_EQ(r.joints_rad.cols(), 7);
  EXPECT_NEAR(r.orientations.row(r.time_s.size() - 1).norm(), 1.0, 1e-9);
  // Held pointing down by the hand: w, x of (0, 1, 0, 0) within a few degrees.
  EXPECT_GT(std::abs(r.orientations(r.time_s.size() - 1, 1)), 0.99);
  EXPECT_EQ(demo.progress.metrics.at("released"), 1.0);
  EXPECT_TRUE(demo.progress.success);
}

TEST(ScriptedTeacher, DemonstrationPushesTheBoxToTheGoal) {
  const Demonstrated demo = demonstrate("push-box", {{"duration_s", 4.0}}, 2, 1);
  const DemonstrationRecording& r = demo.recording;
  const TaskProgress& p = demo.progress;
  std::printf("push demonstration: %.1f s, box goal error %.4f m\n", r.duration_s(),
              p.goal_error_m);
  EXPECT_TRUE(p.success);  // within 3 cm
}

TEST(ScriptedTeacher, APointToPointDemonstrationSettlesAtItsEndAPeriodicOneDoesNot) {
  // The unplug demonstration goes on for a second at its goal (the goal is a rest point of the
  // skill); the wiping one stops when its path does, the hand still moving, since samples at
  // rest on the loop would make a rest point of the cycle that the learned loop stops at.
  const double unplug_path_s = make_task("unplug", {{"duration_s", 3.0}})->intent(0).duration_s();
  const DemonstrationRecording unplug = demonstrate_unplug(3, 0).recording;
  EXPECT_GT(unplug.duration_s(), unplug_path_s + 0.9);
  const DemonstrationRecording wipe = demonstrate("wipe-board", {{"loops", 2}}, 1, 0).recording;
  EXPECT_LT(wipe.duration_s(),
            make_task("wipe-board", {{"loops", 2}})->intent(0).duration_s() + 0.3);
  const Eigen::Index n = wipe.positions_m.rows();
  EXPECT_GT((wipe.positions_m.row(n - 1) - wipe.positions_m.row(n - 2)).norm(), 1e-3);
}

TEST(ScriptedTeacher, RecordingsRepeatPerSeedAndDifferAcrossSeeds) {
  const DemonstrationRecording a = demonstrate_unplug(11, 1).recording;
  const DemonstrationRecording b = demonstrate_unplug(11, 1).recording;
  const DemonstrationRecording c = demonstrate_unplug(12, 1).recording;
  ASSERT_EQ(a.positions_m.rows(), b.positions_m.rows());
  EXPECT_EQ(a.positions_m, b.positions_m);
  EXPECT_EQ(a.joints_rad, b.joints_rad);
  const Eigen::Index n = std::min(a.positions_m.rows(), c.positions_m.rows());
  EXPECT_GT((a.positions_m.topRows(n) - c.positions_m.topRows(n)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ScriptedTeacher, DemonstrationRequiresTheTaskAtItsStart) {
  const auto task = make_task("unplug");
  SimbodyPanda robot;  // the default start pose, not the socket
  task->build_scene(robot);
  ScriptedTeacher teacher(*task, teacher_profile("expert"), 1);
  EXPECT_THAT([&] { teacher.demonstrate(robot, 0); },
              ::testing::ThrowsMessage<InvalidInput>(::testing::HasSubstr("call task.reset")));
}

RobotState at(double t, const Eigen::Vector3d& p,
              const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  RobotState s;
  s.time_s = t;
  s.p_WE_m = p;
  s.V_WE.head<3>() = v;
  return s;
}

/// The expert without input noise, in an episode of `task_name` that has begun: what the
/// deviation, tap, press and stall tests feed states to.
struct CalmExpert {
  explicit CalmExpert(const std::string& task_name)
      : task(make_task(task_name)), teacher(*task, profile(), 1), intent(task->intent(0)) {
    teacher.begin_episode();
  }
  static TeacherProfile profile() {
    TeacherProfile calm = teacher_profile("expert");  // delay 0.15 s, patience 0.5 s
    calm.input_noise = 0.0;
    calm.signal_dependent_noise = 0.0;
    return calm;
  }
  /// A point 80 % along the intended path (in free air for unplug).
  Eigen::Vector3d on_path() const { return intent.position_at(0.8 * intent.duration_s()); }

  std::unique_ptr<Task> task;
  ScriptedTeacher teacher;
  TaskIntent intent;
};

/// Feeds a stuck plug (robot at rest at the seat) for `seconds` at 100 Hz; returns the inputs.
std::vector<TeleopInput> stuck_plug_inputs(const TeacherProfile& profile, std::uint64_t seed,
                                           double seconds) {
  const auto task = make_task("unplug");
  ScriptedTeacher teacher(*task, profile, seed);
  teacher.begin_episode();
  const Eigen::Vector3d seat = task->intent(0).path.front().p_WE_m;
  std::vector<TeleopInput> inputs;
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) {
    inputs.push_back(teacher.feedback(at(0.01 * k, seat), TaskProgress{}));
  }
  return inputs;
}

TEST(ScriptedTeacher, AStuckPlugIsPulledAlongThePullAxisAfterPatienceAndDelay) {
  const TeacherProfile expert = teacher_profile("expert");  // patience 0.5 s, delay 0.15 s
  const std::vector<TeleopInput> inputs = stuck_plug_inputs(expert, 5, 2.5);
  const double first = expert.patience_s + expert.reaction_delay_s;
  const double build_up_s = 1.0;  // the push grows from zero to full deflection in 1 s
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    if (t < first - 0.015) {
      EXPECT_FALSE(inputs[k].active()) << "t = " << t;
    } else if (t < first + build_up_s) {
      // Building up: at most the ramp's value plus 4 sigma of the expert's noise (0.03).
      EXPECT_LE(inputs[k].u.z(), (t - first + 0.015) / build_up_s + 0.12) << "t = " << t;
      EXPECT_LT(inputs[k].u.head<2>().norm(), 0.2) << "t = " << t;
    } else if (t > first + build_up_s + 0.015) {
      EXPECT_GT(inputs[k].u.z(), 0.8) << "t = " << t;
      EXPECT_LT(inputs[k].u.head<2>().norm(), 0.2) << "t = " << t;
      EXPECT_FALSE(inputs[k].goal_pressed);
    }
  }
}

TEST(ScriptedTeacher, TheMotorNoiseGrowsWithTheCommand) {
  // Only signal-dependent noise, SD 0.1 · |u|: while the push is gentle (|u| ≤ 0.15, SD ≤ 0.015)
  // no noise passes the 0.1 dead-band on the other axes; at full push (SD 0.1) some does.
  TeacherProfile hand = teacher_profile("expert");  // patience 0.5 s, delay 0.15 s
  hand.input_noise = 0.0;
  hand.signal_dependent_noise = 0.1;
  hand.dead_band = 0.1;
  hand.push_input = 1.0;
  const std::vector<TeleopInput> inputs = stuck_plug_inputs(hand, 5, 2.8);
  const double first = hand.patience_s + hand.reaction_delay_s;
  int gentle_ticks = 0;
  int full_ticks = 0;
  int full_sideways = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    if (t > first && t < first + 0.15) {
      ++gentle_ticks;
      EXPECT_EQ(inputs[k].u.head<2>().norm(), 0.0) << "t = " << t;
    } else if (t > first + 1.05) {
      ++full_ticks;
      full_sideways += inputs[k].u.x() != 0.0 || inputs[k].u.y() != 0.0;
    }
  }
  EXPECT_GE(gentle_ticks, 10);
  EXPECT_GE(full_ticks, 100);
  // P(|N(0, 0.1)| ≥ 0.1) = 0.32 per axis: about half the ticks; a tenth is far below.
  EXPECT_GT(full_sideways, full_ticks / 10);
}

TEST(ScriptedTeacher, InputsRepeatPerSeedAndDifferAcrossSeeds) {
  const TeacherProfile novice = teacher_profile("novice");
  const auto a = stuck_plug_inputs(novice, 21, 3.0);
  const auto b = stuck_plug_inputs(novice, 21, 3.0);
  const auto c = stuck_plug_inputs(novice, 22, 3.0);
  bool differ = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].u, b[k].u);
    differ = differ || a[k].u != c[k].u;
    for (int i = 0; i < 3; ++i) {  // inside [−1, 1], zero or beyond the dead-band
      EXPECT_LE(std::abs(a[k].u[i]), 1.0);
      EXPECT_TRUE(a[k].u[i] == 0.0 || std::abs(a[k].u[i]) >= novice.dead_band);
    }
  }
  EXPECT_TRUE(differ);
}

TEST(ScriptedTeacher, ADeviationIsPushedBackAndTheGoalButtonPressedOnceAtTheGoal) {
  CalmExpert calm("unplug");
  ScriptedTeacher& teacher = calm.teacher;
  const TaskIntent& intent = calm.intent;
  // Moving along the path but 5 cm off it along −x: after the patience (0.5 s) and the delay
  // (0.15 s), pushed back along +x.
  const Eigen::Vector3d on_path = calm.on_path();
  TeleopInput in;
  for (int k = 0; k < 67; ++k) {
    in = teacher.feedback(
        at(0.01 * k, on_path - Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(0, 0.1, 0)),
        TaskProgress{});
  }
  EXPECT_NEAR(in.u.x(), 0.25, 1e-12);  // 5/m · 5 cm
  EXPECT_EQ(in.u.y(), 0.0);
  // At rest at the path's end: one press, after the delay.
  int presses = 0;
  for (int k = 67; k < 250; ++k) {
    presses +=
        teacher.feedback(at(0.01 * k, intent.path.back().p_WE_m), TaskProgress{}).goal_pressed;
  }
  EXPECT_EQ(presses, 1);
}

// An arm settling at the goal crosses the "at rest" speed (2 cm/s) several times; over real-time
// topics it did so often enough that the teacher labelled the goal up to four times where it
// labelled it once in-process (tests/ros/ros_teaching_test.cpp). One press per arrival: again
// only after the robot has left the goal region (half the goal tolerance) and come back.
TEST(ScriptedTeacher, LabelsTheGoalOncePerArrivalWhileTheArmSettles) {
  CalmExpert calm("unplug");
  ScriptedTeacher& teacher = calm.teacher;
  const Eigen::Vector3d goal = calm.intent.path.back().p_WE_m;
  const double radius_m = 0.5 * calm.intent.goal_tolerance_m;
  int presses = 0;
  int k = 0;
  // One policy tick (100 Hz) at p with speed v along x.
  auto feed = [&](const Eigen::Vector3d& p, double v) {
    presses +=
        teacher.feedback(at(0.01 * k++, p, Eigen::Vector3d(v, 0, 0)), TaskProgress{}).goal_pressed;
  };
  // 3 s 2 mm from the goal, alternating 0.1 s below and 0.1 s above the rest speed.
  for (int i = 0; i < 300; ++i)
    feed(goal + Eigen::Vector3d(0.002, 0, 0), (i / 10) % 2 ? 0.03 : 0.005);
  EXPECT_EQ(presses, 1) << "a settling arm is labelled once";
  // Away from the goal (beyond the region) for 0.5 s, then back and at rest: a second arrival.
  for (int i = 0; i < 50; ++i) feed(goal + Eigen::Vector3d(2.0 * radius_m, 0, 0), 0.0);
  for (int i = 0; i < 100; ++i) feed(goal, 0.0);
  EXPECT_EQ(presses, 2) << "a new arrival is labelled again";
}

TEST(ScriptedTeacher, ADeviationIsCorrectedByATapThenWatched) {
  // Move and wait: once the deviation has lasted the patience (0.5 s), a 50 ms tap reaches the
  // device one delay (0.15 s) later; no new tap until its effect was seen (tap + 2 delays).
  // The expert's tap is calibrated to the device: at 100 Hz each tick moves the attractor by
  // u·Δ_lim (Δ_lim = 4 cm), so the 50 ms tap for a 5 cm deviation adds up to 5 cm.
  CalmExpert calm("unplug");
  ScriptedTeacher& teacher = calm.teacher;
  const Eigen::Vector3d on_path = calm.on_path();
  double first_tap_sum = 0.0;
  for (int k = 0; k < 150; ++k) {
    const double t = 0.01 * k;
    const TeleopInput in = teacher.feedback(
        at(t, on_path - Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(0, 0.1, 0)), TaskProgress{});
    // Decisions at 0.5 s and 0.5 + 0.05 + 0.3 = 0.85 s, each on the device 0.15 s later.
    const bool tap = (t > 0.655 && t < 0.695) || (t > 1.005 && t < 1.045);
    const bool quiet = t < 0.645 || (t > 0.705 && t < 0.995) || (t > 1.055 && t < 1.345);
    if (t < 0.8) first_tap_sum += in.u.x();
    if (tap) {
      EXPECT_NEAR(in.u.x(), 0.25, 1e-12) << "t = " << t;
    }
    if (quiet) {
      EXPECT_FALSE(in.active()) << "t = " << t;
    }
  }
  EXPECT_NEAR(first_tap_sum * 0.04, 0.05, 1e-9);  // 5 ticks × 0.25 × 4 cm
}

TEST(ScriptedTeacher, ARobotMovingBackOntoThePathIsNotPushed) {
  // 3 cm off the path but coming back at 0.2 m/s (a first-order return): where the robot will
  // be when an input would arrive (0.15 s later) is on the path, so the person does not push.
  CalmExpert calm("unplug");
  ScriptedTeacher& teacher = calm.teacher;
  const Eigen::Vector3d on_path = calm.on_path();
  for (int k = 0; k < 40; ++k) {
    const double t = 0.01 * k;
    const double off_m = 0.03 * std::exp(-t / 0.15);  // a first-order return, 0.15 s
    const Eigen::Vector3d p = on_path - Eigen::Vector3d(off_m, 0, 0);
    const Eigen::Vector3d v(off_m / 0.15, 0.0, 0.0);
    const TeleopInput in = teacher.feedback(at(t, p, v), TaskProgress{});
    EXPECT_FALSE(in.active()) << "t = " << t;
  }
}

/// Moves along the wipe-board intent's loops (on the path, at its speed) pressing with
/// `press_n` on the board; returns the inputs.
std::vector<TeleopInput> wiping_inputs(double press_n) {
  CalmExpert calm("wipe-board");
  ScriptedTeacher& teacher = calm.teacher;
  const TaskIntent& intent = calm.intent;
  const double start = intent.path[1].time_s;  // on the board
  std::vector<TeleopInput> inputs;
  TaskProgress progress;
  progress.contact_force_W_n = Eigen::Vector3d(0, 0, press_n);  // the board pushes back up
  for (int k = 0; k < 300; ++k) {
    const double t = start + 0.01 * k;
    const Eigen::Vector3d v = (intent.position_at(t + 0.01) - intent.position_at(t)) / 0.01;
    inputs.push_back(teacher.feedback(at(0.01 * k, intent.position_at(t), v), progress));
  }
  return inputs;
}

TEST(ScriptedTeacher, PressingTooLightlyOnTheBoardIsPushedDownAfterPatience) {
  const std::vector<TeleopInput> light = wiping_inputs(1.0);  // the intent asks for 12 N
  const std::vector<TeleopInput> firm = wiping_inputs(12.0);
  const TeacherProfile expert = teacher_profile("expert");
  const double first = expert.patience_s + expert.reaction_delay_s;
  for (std::size_t k = 0; k < light.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    const double build_up_s = 1.0;  // the press grows from zero to full deflection in 1 s
    if (t < first - 0.015) {
      EXPECT_EQ(light[k].u.z(), 0.0) << "t = " << t;
    } else if (t < first + build_up_s - 0.015) {
      EXPECT_LE(light[k].u.z(), 0.0) << "t = " << t;
      EXPECT_GE(light[k].u.z(), -(t - first + 0.015) / build_up_s) << "t = " << t;
    } else if (t > first + build_up_s + 0.015) {
      EXPECT_LT(light[k].u.z(), -0.9) << "t = " << t;
    }
    EXPECT_EQ(firm[k].u.z(), 0.0) << "t = " << t;
  }
}

TEST(ScriptedTeacher, ARobotStalledOnTheBoardIsPushedAlongThePathNotIntoTheBoard) {
  // Pressing firmly but standing still where the loop should go on: the stall push follows the
  // path (in the board's plane), since the board's force is across the motion.
  CalmExpert calm("wipe-board");
  ScriptedTeacher& teacher = calm.teacher;
  const TaskIntent& intent = calm.intent;
  const double on_board_s = intent.path[1].time_s + 0.3;
  const Eigen::Vector3d p = intent.position_at(on_board_s);
  const Eigen::Vector3d ahead =
      (intent.position_at(on_board_s + 0.5) - p).normalized();  // the teacher's look-ahead
  TaskProgress progress;
  progress.contact_force_W_n = Eigen::Vector3d(0, 0, 20.0);  // firm: no light-press push
  TeleopInput in;
  for (int k = 0; k < 250; ++k) in = teacher.feedback(at(0.01 * k, p), progress);
  ASSERT_TRUE(in.active());
  EXPECT_GT(in.u.normalized().dot(ahead), 0.99);
  EXPECT_EQ(in.u.z(), 0.0);
}

TEST(ScriptedTeacher, TheGoalButtonIsNotPressedOnAPeriodicTask) {
  // Following all loops of the wiping intent, pressing firmly, then resting at the path's end:
  // a wiping skill is its cycle, and a goal label on the loop would be a rest point on it.
  CalmExpert calm("wipe-board");
  const TaskIntent& intent = calm.intent;
  ASSERT_GT(intent.loops, 1);
  TaskProgress progress;
  progress.contact_force_W_n = Eigen::Vector3d(0, 0, 20.0);
  const double duration = intent.duration_s();
  int presses = 0;
  for (int k = 0; 0.01 * k < duration + 2.0; ++k) {
    const double t = std::min(0.01 * k, duration);
    const Eigen::Vector3d v =
        t < duration
            ? Eigen::Vector3d((intent.position_at(t + 0.01) - intent.position_at(t)) / 0.01)
            : Eigen::Vector3d::Zero();
    presses += calm.teacher.feedback(at(0.01 * k, intent.position_at(t), v), progress).goal_pressed;
  }
  EXPECT_EQ(presses, 0);
}

TEST(ScriptedTeacher, ADeviationWithinTheTasksToleranceOrBrieferThanPatienceIsLeftAlone) {
  // unplug's goal tolerance is 3 cm: a person carrying the plug there does not steer it on 2 cm
  // (beyond the expert's own 1 cm); and a 5 cm swing that is over within 0.4 s (the recoil when
  // the plug gives) is not fought (patience 0.5 s).
  {
    CalmExpert calm("unplug");
    const Eigen::Vector3d on_path = calm.on_path();
    for (int k = 0; k < 200; ++k) {
      const TeleopInput in = calm.teacher.feedback(
          at(0.01 * k, on_path - Eigen::Vector3d(0.02, 0, 0), Eigen::Vector3d(0, 0.1, 0)),
          TaskProgress{});
      EXPECT_FALSE(in.active()) << "k = " << k;
    }
  }
  {
    CalmExpert calm("unplug");
    const Eigen::Vector3d on_path = calm.on_path();
    for (int k = 0; k < 200; ++k) {
      const double off_m = k < 40 ? 0.05 : 0.0;
      const TeleopInput in = calm.teacher.feedback(
          at(0.01 * k, on_path - Eigen::Vector3d(off_m, 0, 0), Eigen::Vector3d(0, 0.1, 0)),
          TaskProgress{});
      EXPECT_FALSE(in.active()) << "k = " << k;
    }
  }
}

TEST(ScriptedTeacher, APlugShortOfFullDepthIsPushedInNotLabelledAsTheGoal) {
  // 2 mm short of full depth the insertion has not succeeded (it needs 1 mm): the person pushes
  // on after patience and does not press the goal button; seated, they press it once. (With a
  // 5 mm goal tolerance they pressed it, and stopped pushing, up to 2.5 mm short.)
  CalmExpert calm("insert-plug");
  const Eigen::Vector3d seated = calm.intent.path.back().p_WE_m;
  const Eigen::Vector3d short_of_it = seated + Eigen::Vector3d(0, 0, 0.002);
  int presses = 0;
  TeleopInput in;
  for (int k = 0; k < 150; ++k) {
    in = calm.teacher.feedback(at(0.01 * k, short_of_it), TaskProgress{});
    presses += in.goal_pressed;
  }
  EXPECT_EQ(presses, 0);
  EXPECT_LT(in.u.z(), 0.0);  // pushing down, along the insertion
  CalmExpert seated_calm("insert-plug");
  for (int k = 0; k < 150; ++k) {
    presses += seated_calm.teacher.feedback(at(0.01 * k, seated), TaskProgress{}).goal_pressed;
  }
  EXPECT_EQ(presses, 1);
}

}  // namespace
}  // namespace ilosa::tasks
