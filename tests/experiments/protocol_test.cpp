// The shipped experiments run the paper's protocols: A's teaching ends when a round needs no
// correction (a goal label is not one); A′ teaches one policy per seed and varies only what the
// evaluation executes; B takes the box away by progress, not by the clock; C's obstacle variant
// demonstrates the free loop and places the shelf afterwards.
#include <gtest/gtest.h>

#include <map>

#include "experiments/episode.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/run_plan.hpp"
#include "tasks/task_registry.hpp"

namespace ilosa::experiments {
namespace {

std::map<std::string, RunConfig> variants_of(const std::string& file, std::uint64_t seed = 1) {
  const auto e = read_experiment(std::string(ILOSA_SOURCE_DIR) + "/experiments/" + file);
  std::map<std::string, RunConfig> out;
  for (const auto& run : plan_runs(e))
    if (run.seed == seed) out[run.variant] = run.config;
  return out;
}

std::unique_ptr<tasks::Task> task_from(const std::string& name, const nlohmann::json& parameters) {
  tasks::ParameterMap map;
  for (auto it = parameters.begin(); it != parameters.end(); ++it)
    map[it.key()] = it->get<double>();
  return tasks::make_task(name, map);
}

// The teacher presses the goal button on every arrival. Counted as feedback, that press kept the
// teaching going to the round cap in every A run, and flagged every run's rounds as censored.
TEST(ExperimentProtocols, ATeachingEndsOnASuccessfulRoundWithOnlyAGoalLabel) {
  PlannedRun run;
  run.group = run.variant = "one-demo";
  run.seed = 1;
  run.config = variants_of("A-unplug.yaml").at("one-demo");
  const int cap = run.config.interaction.max_correction_rounds;
  ASSERT_GE(cap, 3);
  const auto m = run_episode(run).record.metrics;
  EXPECT_GE(m.at("goal_labels"), 1.0);
  EXPECT_LT(m.at("interaction_rounds"), cap);
  EXPECT_EQ(m.at("rounds_at_cap"), 0.0);
  // Every round but the last, the quiet one, corrected the policy.
  EXPECT_EQ(m.at("correction_rounds"), m.at("interaction_rounds") - 1);
}

TEST(ExperimentProtocols, APrimeTeachesBothVariantsAlikeAndVariesOnlyTheEvaluatedPrior) {
  const auto v = variants_of("A2-unplug-disturbance.yaml");
  ASSERT_EQ(v.count("prior-on") + v.count("prior-off"), 2u);
  nlohmann::json on = v.at("prior-on").to_json(), off = v.at("prior-off").to_json();
  EXPECT_EQ(on["evaluation"]["stabilizer"], "variance-gradient");
  EXPECT_EQ(off["evaluation"]["stabilizer"], "none");
  // Everything that teaches (task, teacher, learner, robot, interaction) is the same, and so are
  // the seeded pushes.
  on["evaluation"].erase("stabilizer");
  off["evaluation"].erase("stabilizer");
  EXPECT_EQ(on, off);
}

TEST(ExperimentProtocols, BTakesTheBoxAwayHalfWayThroughThePushNotByTheClock) {
  const auto v = variants_of("B-push-box.yaml");
  for (const char* name : {"variable-stiffness-contact-loss", "attractor-only-contact-loss"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(v.count(name));
    const nlohmann::json p = evaluation_task_parameters(v.at(name));
    EXPECT_FALSE(p.contains("remove_box_at_s") && p["remove_box_at_s"].get<double>() >= 0);
    ASSERT_TRUE(p.contains("remove_box_at_progress"));
    EXPECT_GT(p["remove_box_at_progress"].get<double>(), 0.0);
    EXPECT_LT(p["remove_box_at_progress"].get<double>(), 1.0);
  }
  // The baseline's own full push, taught as its contact-loss variant is, shows whether it works.
  ASSERT_TRUE(v.count("attractor-only"));
  nlohmann::json full = v.at("attractor-only").to_json();
  nlohmann::json loss = v.at("attractor-only-contact-loss").to_json();
  full["evaluation"].erase("task_parameters");
  loss["evaluation"].erase("task_parameters");
  EXPECT_EQ(full, loss);
}

TEST(ExperimentProtocols, CDemonstratesTheFreeLoopAndPlacesTheObstacleAfterwards) {
  const auto v = variants_of("C-wipe-board.yaml");
  const RunConfig& obstacle = v.at("obstacle");
  const RunConfig& free = v.at("free");
  EXPECT_EQ(obstacle.task_parameters.at("obstacle").get<double>(), 1.0);
  const auto demo_task = task_from(obstacle.task, demonstration_task_parameters(obstacle));
  const auto free_task = task_from(free.task, demonstration_task_parameters(free));
  const auto corrected_task = task_from(obstacle.task, obstacle.task_parameters);
  EXPECT_EQ(demo_task->parameters().get_int("obstacle"), 0);
  // The demonstration traces the free loop; the person's corrections refer to the loop that
  // passes under the shelf.
  const auto demo_path = demo_task->intent(0).path, free_path = free_task->intent(0).path;
  const auto safe_path = corrected_task->intent(0).path;
  ASSERT_EQ(demo_path.size(), free_path.size());
  double demo_vs_free = 0, demo_vs_safe = 0;
  for (std::size_t i = 0; i < demo_path.size(); ++i) {
    demo_vs_free = std::max(demo_vs_free, (demo_path[i].p_WE_m - free_path[i].p_WE_m).norm());
    if (i < safe_path.size())
      demo_vs_safe = std::max(demo_vs_safe, (demo_path[i].p_WE_m - safe_path[i].p_WE_m).norm());
  }
  EXPECT_LT(demo_vs_free, 1e-12);
  EXPECT_GT(demo_vs_safe, 0.005);
}

}  // namespace
}  // namespace ilosa::experiments
