// The reflexes in a run's record and the experiment's summary: metrics.json's `reflexes` list
// and its reflex metrics, summary.json's counts per variant, and `robot.reflexes` in configs.
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "experiments/episode.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/reflex_record.hpp"
#include "experiments/result_files.hpp"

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

}  // namespace
}  // namespace ilosa::experiments
