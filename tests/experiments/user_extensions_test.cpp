// The worked examples of docs/extending.md (examples/extending/) plug into an experiment by
// name alone: a user's task, kernel, update rule, stabiliser and optimiser, registered from
// outside the library, are checked where the config is read and run a whole episode
// (demonstration, teaching, evaluation) like the library's own.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "experiments/episode.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/yaml_json.hpp"
#include "extending/cauchy_kernel.hpp"
#include "extending/half_step_rule.hpp"
#include "extending/reach_task.hpp"
#include "extending/restarting_optimizer.hpp"
#include "extending/variance_scaled_stabilizer.hpp"

namespace ilosa::experiments {
namespace {

[[maybe_unused]] const bool kUserExtensionsRegistered = [] {
  user_kernels::register_cauchy_kernel();
  user_rules::register_half_step_rule();
  user_stabilizers::register_variance_scaled_stabilizer();
  user_optimizers::register_restarting_optimizer();
  user_tasks::register_reach_task();
  return true;
}();

const std::string kUserExperiment = R"(name: user-extensions
task: {name: reach, parameters: {goal_y_m: 0.1}}
teacher: {profile: expert}
learner:
  attractor_kernel: const*cauchy(ard,length_scale=0.05,bounds=[0.01,0.2])+white(noise=1e-4,bounds=[1e-6,1e-2])
  update_rule: half-kernel-scaled
  stabilizer: variance-scaled
  optimizer: nlopt-lbfgs-restarted
  optimizer_restarts: 1
interaction: {max_correction_rounds: 1, duration_s: 6}
evaluation: {rollouts: 1, duration_s: 6, stabilizer: variance-scaled}
seeds: [1]
)";

ExperimentDefinition parse(const std::string& yaml) {
  return parse_experiment(parse_yaml(yaml, "user.yaml"), "user.yaml");
}

TEST(UserExtensions, RunAnEpisodeByNameLikeTheLibrarysOwn) {
  const auto runs = plan_runs(parse(kUserExperiment));
  ASSERT_EQ(runs.size(), 1u);
  const auto result = run_episode(runs.front());
  ASSERT_TRUE(result.record.ok) << result.record.error;
  const auto& m = result.record.metrics;
  // The free-space reach is learned from the one demonstration: the evaluation ends at the goal.
  EXPECT_EQ(m.at("success_rate"), 1.0);
  EXPECT_LT(m.at("goal_error_m"), 0.02);
  // It got there by moving (the start is 25 cm from the goal), at a speed a Panda can reach.
  EXPECT_GT(m.at("eval_peak_speed_mps"), 0.03);
  EXPECT_LT(m.at("eval_peak_speed_mps"), 1.7);
  EXPECT_GT(m.at("demo_peak_speed_mps"), 0.03);
  const nlohmann::json config = result.record.config;
  EXPECT_EQ(config["task"]["name"], "reach");
  EXPECT_EQ(config["learner"]["update_rule"], "half-kernel-scaled");
  EXPECT_EQ(config["learner"]["stabilizer"], "variance-scaled");
  EXPECT_EQ(config["learner"]["optimizer"], "nlopt-lbfgs-restarted");
}

TEST(UserExtensions, TheirNamesAndParametersAreCheckedWhenTheConfigIsRead) {
  auto error_of = [](const std::string& yaml) -> std::string {
    try {
      parse(yaml);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  using ::testing::HasSubstr;
  EXPECT_THAT(error_of("name: t\ntask: {name: reach, parameters: {goal_x_m: 2}}\n"),
              HasSubstr("goal_x_m"));
  EXPECT_THAT(error_of("name: t\ntask: {name: reach, parameters: {goal_z_m: 0.3}}\n"),
              HasSubstr("goal_z_m"));
  EXPECT_THAT(error_of("name: t\ntask: {name: reach}\nlearner: {update_rule: half-kernel}\n"),
              HasSubstr("half-kernel-scaled"));
  EXPECT_EQ(error_of("name: t\ntask: {name: reach}\n"), "");
}

}  // namespace
}  // namespace ilosa::experiments
