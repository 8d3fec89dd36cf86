// The reflexes in a run's record and the experiment's summary: metrics.json's `reflexes` list
// and its reflex metrics, summary.json's counts per variant, and `robot.reflexes` in configs.
#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.hpp"
#include "control/simbody_panda.hpp"
#include "experiments/episode.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/reflex_record.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"

namespace ilosa::experiments {
namespace {

ReflexEvent event(Phase phase, int episode, const char* limit, double at_s, double value) {
  ReflexEvent e;
  e.phase = phase;
  e.episode = episode;
  e.reflex.limit = limit;
  e.reflex.joint = 6;
  e.reflex.at_s = at_s;
  e.reflex.limit_value = 2.61;
  e.reflex.value = value;
  return e;
}

TEST(ReflexRecord, TheRunRecordKeepsEveryReflexAndTheFirstEvaluationOnesValues) {
  const std::vector<ReflexEvent> events = {
      event(Phase::kInteraction, 0, "joint_velocity", 4.2, 2.7),
      event(Phase::kEvaluation, 0, "joint_velocity", 1.4, 2.9),
      event(Phase::kEvaluation, 2, "cartesian_translation_velocity", 0.3, 1.8)};
  std::map<std::string, double> metrics;
  add_reflex_metrics(events, metrics);
  EXPECT_EQ(metrics.at("reflex"), 2.0);  // evaluation roll-outs ended by a reflex
  EXPECT_EQ(metrics.at("reflex_at_s"), 1.4);
  EXPECT_EQ(metrics.at("reflex_limit"), 2.61);
  EXPECT_EQ(metrics.at("reflex_value"), 2.9);

  RunRecord r;
  r.id = "default/seed-1";
  r.group = "default";
  r.variant = "default";
  r.metrics = metrics;
  r.reflexes = reflexes_to_json(events);
  const RunRecord back = RunRecord::from_json(r.to_json(), "test");
  ASSERT_EQ(back.reflexes.size(), 3u);
  EXPECT_EQ(back.reflexes[1]["reflex"], "joint_velocity");
  EXPECT_EQ(back.reflexes[1]["phase"], "evaluation");
  EXPECT_EQ(back.reflexes[1]["joint"], 6);
  EXPECT_EQ(back.reflexes[1]["reflex_at_s"], 1.4);
  EXPECT_EQ(back.reflexes[1]["reflex_value"], 2.9);
  EXPECT_EQ(back.reflexes[0]["phase"], "interaction");

  std::map<std::string, double> none;
  add_reflex_metrics({}, none);
  EXPECT_EQ(none.at("reflex"), 0.0);
  EXPECT_EQ(none.count("reflex_at_s"), 0u);

  // The summary counts the evaluation reflexes per variant and per limit.
  RunRecord quiet = r;
  quiet.id = "default/seed-2";
  quiet.reflexes = reflexes_to_json({});
  quiet.metrics["reflex"] = 0.0;
  quiet.metrics.erase("reflex_at_s");
  const Summary s = Summary::from_json(summarize({r, quiet}, "D", 2).to_json(), "test");
  const GroupSummary& g = s.groups.at("default");
  EXPECT_EQ(g.reflexes, 2);
  EXPECT_EQ(g.reflex_limits.at("joint_velocity"), 1);
  EXPECT_EQ(g.reflex_limits.at("cartesian_translation_velocity"), 1);
  EXPECT_DOUBLE_EQ(g.metrics.at("reflex").mean, 1.0);
}

TEST(ReflexRecord, PeakAccelerationsAreRecordedPerPhaseAndAbsentWithoutRollOuts) {
  control::MotionPeaks eval;
  eval.joint_acceleration_ratio = 3.5;
  eval.joint = 6;
  eval.joint_acceleration_rad_per_s2 = -70.0;
  eval.tcp_acceleration_m_per_s2 = 21.0;
  eval.tcp_angular_acceleration_rad_per_s2 = 40.0;
  eval.ticks = 100;
  std::map<std::string, double> m;
  add_motion_peak_metrics(eval, control::MotionPeaks{}, m);
  EXPECT_EQ(m.at("peak_joint_acceleration_ratio"), 3.5);
  EXPECT_EQ(m.at("peak_joint_acceleration_joint"), 6.0);
  EXPECT_EQ(m.at("peak_joint_acceleration_radps2"), -70.0);
  EXPECT_EQ(m.at("peak_tcp_acceleration_mps2"), 21.0);
  EXPECT_EQ(m.at("peak_tcp_angular_acceleration_radps2"), 40.0);
  EXPECT_TRUE(std::isnan(m.at("interaction_peak_joint_acceleration_ratio")));
  EXPECT_TRUE(std::isnan(m.at("interaction_peak_tcp_acceleration_mps2")));
}

TEST(ReflexRecord, RobotReflexesIsReadFromTheConfigAndReachesTheSimulatedArm) {
  const nlohmann::json base = {{"task", {{"name", "unplug"}}}};
  const RunConfig plain = parse_run_config(base);
  EXPECT_EQ(plain.robot.reflexes, control::ReflexMode::kFranka);
  EXPECT_EQ(robot_options_for_run({}, plain.robot).reflexes, control::ReflexMode::kFranka);
  nlohmann::json off = base;
  off["robot"] = {{"reflexes", "off"}};
  const RunConfig c = parse_run_config(off);
  EXPECT_EQ(robot_options_for_run({}, c.robot).reflexes, control::ReflexMode::kOff);
  EXPECT_EQ(c.to_json()["robot"]["reflexes"], "off");
  nlohmann::json bad = base;
  bad["robot"] = {{"reflexes", "on"}};
  try {
    parse_run_config(bad);
    FAIL() << "no error for reflexes: on";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("robot.reflexes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'on'"), std::string::npos) << e.what();
  }
}

TEST(ReflexRecord, CollisionThresholdsAreReadFromTheConfigWithTheirRanges) {
  const nlohmann::json base = {{"task", {{"name", "unplug"}}}};
  const RunConfig plain = parse_run_config(base);
  EXPECT_EQ(plain.robot.collision_thresholds.cartesian_wrench, control::Vector6d::Constant(50.0));
  nlohmann::json raised = base;
  raised["robot"] = {{"collision_thresholds", {{"cartesian_wrench", {80, 80, 80, 20, 20, 20}}}}};
  const RunConfig c = parse_run_config(raised);
  const control::SimbodyPandaOptions o = robot_options_for_run({}, c.robot);
  EXPECT_EQ(o.collision_thresholds.cartesian_wrench[0], 80.0);
  EXPECT_EQ(o.collision_thresholds.cartesian_wrench[5], 20.0);
  EXPECT_EQ(o.collision_thresholds.joint_torque_nm, control::Vector7d::Constant(50.0));
  EXPECT_EQ(c.to_json()["robot"]["collision_thresholds"]["cartesian_wrench"][0], 80.0);
  for (const nlohmann::json& wrong :
       {nlohmann::json{{"cartesian_wrench", {80, 80, 80}}},
        nlohmann::json{{"joint_torque_nm", {50, 50, 50, -1, 50, 50, 50}}},
        nlohmann::json{{"joint_torque", {50, 50, 50, 50, 50, 50, 50}}}}) {
    nlohmann::json bad = base;
    bad["robot"] = {{"collision_thresholds", wrong}};
    try {
      parse_run_config(bad);
      FAIL() << "no error for " << wrong.dump();
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("robot.collision_thresholds"), std::string::npos)
          << e.what();
    }
  }
}

// A demonstration that the collision reflex stops (a lab's thresholds far below the teacher's
// pull on the latched plug) is recorded as such and ends where the arm stopped.
TEST(ReflexRecord, AReflexDuringADemonstrationIsRecordedWithItsPhase) {
  nlohmann::json config = {{"task", {{"name", "unplug"}}},
                           {"interaction", {{"max_correction_rounds", 0}}},
                           {"evaluation", {{"rollouts", 1}, {"duration_s", 0.5}}}};
  config["robot"] = {{"collision_thresholds", {{"cartesian_wrench", {5, 5, 5, 50, 50, 50}}}}};
  PlannedRun run;
  run.group = run.variant = "low-thresholds";
  run.config = parse_run_config(config);
  const EpisodeOutput out = run_episode(run);
  EXPECT_EQ(out.record.metrics.at("demonstration_reflexes"), 1.0);
  ASSERT_GE(out.record.reflexes.size(), 1u);
  EXPECT_EQ(out.record.reflexes[0]["phase"], "demonstration");
  EXPECT_EQ(out.record.reflexes[0]["reflex"], "cartesian_reflex");
  EXPECT_GT(out.record.reflexes[0]["reflex_value"].get<double>() *
                out.record.reflexes[0]["reflex_value"].get<double>(),
            25.0);
  // The recording stopped with the arm: far shorter than the 7 s demonstration.
  EXPECT_LT(out.record.metrics.at("demo_time_s"), 6.0);
  // The evaluation's peak accelerations are in the record (no interaction rounds: NaN there).
  EXPECT_GT(out.record.metrics.at("peak_joint_acceleration_ratio"), 0.0);
  EXPECT_GE(out.record.metrics.at("peak_joint_acceleration_joint"), 1.0);
  EXPECT_GT(out.record.metrics.at("peak_tcp_acceleration_mps2"), 0.0);
  EXPECT_TRUE(std::isnan(out.record.metrics.at("interaction_peak_tcp_acceleration_mps2")));
}

// A′'s prior-off arm, pushed (seed 2): the Panda's reflex stops it at 2.5 rad/s, and the roll-out
// is a failure that the record names. Without the reflexes the same policy drives the TCP far
// past the 1.7 m/s a Panda allows, which is why they are on by default.
TEST(ReflexRecord, AnEvaluationEndedByAReflexIsAFailedRollOutNamedInTheRecord) {
  const auto e =
      read_experiment(std::string(ILOSA_SOURCE_DIR) + "/experiments/A2-unplug-disturbance.yaml");
  PlannedRun run;
  for (const auto& r : plan_runs(e))
    if (r.variant == "prior-off" && r.seed == 2) run = r;
  ASSERT_EQ(run.variant, "prior-off");
  ASSERT_EQ(run.config.robot.reflexes, control::ReflexMode::kFranka);
  const EpisodeOutput with = run_episode(run);
  EXPECT_EQ(with.record.metrics.at("reflex"), 1.0);
  EXPECT_EQ(with.record.metrics.at("success_rate"), 0.0);
  ASSERT_EQ(with.record.reflexes.size(), 1u);
  EXPECT_EQ(with.record.reflexes[0]["phase"], "evaluation");
  EXPECT_LE(with.record.metrics.at("eval_peak_speed_mps"), 1.7);

  run.config.robot.reflexes = control::ReflexMode::kOff;
  const EpisodeOutput without = run_episode(run);
  EXPECT_EQ(without.record.metrics.at("reflex"), 0.0);
  EXPECT_GT(without.record.metrics.at("eval_peak_speed_mps"), 1.7);
  EXPECT_EQ(without.record.metrics.at("success_rate"), 0.0);
}

}  // namespace
}  // namespace ilosa::experiments
