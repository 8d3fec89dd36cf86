// Experiment configs: YAML typing, defaults, every kind of validation error naming the field path
// and the value, quick mode, variants and sweeps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/errors.hpp"
#include "experiments/episode.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/yaml_json.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"

namespace ilosa::experiments {
namespace {

ExperimentDefinition parse(const std::string& yaml, bool quick = false) {
  return parse_experiment(parse_yaml(yaml, "test.yaml"), "test.yaml", quick);
}

// The message of the InvalidInput that parsing `yaml` throws ("" if none).
std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

const std::string kBase = "name: t\ntask: {name: unplug}\n";

TEST(ExperimentsYaml, PlainScalarsAreTypedAndQuotedOnesAreStrings) {
  const auto j = parse_yaml("a: 1\nb: 1.5\nc: true\nd: '2'\ne: ~\nf: text\ng: [1, x]\n", "y");
  EXPECT_TRUE(j["a"].is_number_integer());
  EXPECT_DOUBLE_EQ(j["b"].get<double>(), 1.5);
  EXPECT_EQ(j["c"], true);
  EXPECT_EQ(j["d"], "2");
  EXPECT_TRUE(j["e"].is_null());
  EXPECT_EQ(j["f"], "text");
  EXPECT_EQ(j["g"][1], "x");
}

TEST(ExperimentsYaml, DuplicateKeysAndBadSyntaxNameTheSource) {
  EXPECT_THROW(parse_yaml("a: 1\na: 2\n", "dup.yaml"), InvalidInput);
  // A key that is a list or a mapping used to become the empty name.
  EXPECT_THROW(parse_yaml("[a, b]: 1\n", "key.yaml"), InvalidInput);
  EXPECT_THROW(parse_yaml("name: x\n? {a: 1}\n: 2\n", "key.yaml"), InvalidInput);
  try {
    parse_yaml("a: [1, 2\n", "bad.yaml");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos);
  }
}

TEST(ExperimentsConfig, DefaultsAreValidAndFilledIn) {
  const auto e = parse(kBase);
  EXPECT_EQ(e.name, "t");
  ASSERT_EQ(e.variants.size(), 1u);
  EXPECT_EQ(e.variants[0].name, "default");
  EXPECT_EQ(e.seeds, std::vector<std::uint64_t>{1});
  const RunConfig c = parse_run_config(e.run_part);
  EXPECT_EQ(c.task, "unplug");
  EXPECT_EQ(c.teacher.profiles, std::vector<std::string>{"expert"});
  EXPECT_EQ(c.teacher.demonstrations, 1);
  EXPECT_FALSE(c.evaluation.disturbance);
  EXPECT_EQ(c.learner.update_rule, learners::LearnerConfig{}.update_rule);
}

TEST(ExperimentsConfig, LearnerPresetAndOverridesAndDisturbance) {
  const auto e = parse(kBase +
                       "learner: {preset: reference, update_rule: pseudo-inverse}\n"
                       "evaluation: {rollouts: 2, disturbance: {mean_n: 12, axes: [1, 0, 1]}}\n"
                       "seeds: {first: 3, count: 2}\n");
  const RunConfig c = parse_run_config(e.run_part);
  EXPECT_EQ(c.learner_preset, "reference");
  EXPECT_EQ(c.learner.force_split, "one-sided");  // from the preset
  EXPECT_EQ(c.learner.update_rule, "pseudo-inverse");
  EXPECT_TRUE(c.evaluation.disturbance);
  EXPECT_DOUBLE_EQ(c.evaluation.disturbance_options.mean_n, 12);
  EXPECT_DOUBLE_EQ(c.evaluation.disturbance_options.axes.y(), 0);
  EXPECT_EQ(c.evaluation.rollouts, 2);
  EXPECT_EQ(e.seeds, (std::vector<std::uint64_t>{3, 4}));
  // The resolved config parses back to the same values.
  const RunConfig again = parse_run_config(
      nlohmann::json{{"task", {{"name", "unplug"}}}, {"learner", c.to_json()["learner"]}});
  EXPECT_EQ(again.learner.update_rule, "pseudo-inverse");
}

TEST(ExperimentsConfig, LearnerRegressorAndInducing) {
  const RunConfig c =
      parse_run_config(parse(kBase + "learner: {regressor: sparse-vfe, inducing: 64}\n").run_part);
  EXPECT_EQ(c.learner.regressor, "sparse-vfe");
  EXPECT_EQ(c.learner.inducing, 64);
  EXPECT_EQ(c.learner.inducing_selection, "subsample");
  EXPECT_EQ(parse_run_config(parse(kBase).run_part).learner.regressor, "exact");
  // Results record the resolved fields, and they parse back.
  const nlohmann::json learner = c.to_json()["learner"];
  EXPECT_EQ(learner["regressor"], "sparse-vfe");
  EXPECT_EQ(learner["inducing"], 64);
  EXPECT_EQ(parse_run_config(nlohmann::json{{"task", {{"name", "unplug"}}}, {"learner", learner}})
                .learner.inducing,
            64);
  EXPECT_EQ(
      error_of(kBase + "learner: {regressor: dense}\n"),
      "learner.regressor: must be one of " + join_names(gp::regressor_names()) + ", got 'dense'");
  EXPECT_EQ(error_of(kBase + "learner: {regressor: sparse-vfe, inducing: 0}\n"),
            "learner.inducing: must be >= 1, got 0");
  EXPECT_EQ(error_of(kBase + "learner: {inducing: 6.5}\n"),
            "learner.inducing: must be an integer, got 6.5");
  EXPECT_EQ(error_of(kBase + "learner: {inducing_selection: random}\n"),
            "learner.inducing_selection: must be one of " +
                join_names(gp::inducing_selection_names()) + ", got 'random'");
  EXPECT_EQ(error_of(kBase + "sweep: {learner.regressor: [exact, sparse-vfa]}\n"),
            "sweep.learner.regressor[1].learner.regressor: must be one of " +
                join_names(gp::regressor_names()) + ", got 'sparse-vfa'");
}

TEST(ExperimentsConfig, RobotJointFrictionReachesTheSimulatedArm) {
  const RunConfig plain = parse_run_config(parse(kBase).run_part);
  EXPECT_FALSE(plain.robot.joint_friction);
  EXPECT_FALSE(robot_options_for_run({}, plain.robot).joint_friction);
  const RunConfig c = parse_run_config(
      parse(kBase + "robot: {joint_friction: true, max_position_error_m: 0.2}\n").run_part);
  EXPECT_TRUE(c.robot.joint_friction);
  const control::SimbodyPandaOptions options = robot_options_for_run({}, c.robot);
  EXPECT_TRUE(options.joint_friction);
  EXPECT_DOUBLE_EQ(options.controller.max_position_error_m, 0.2);
  // Results record the setting, and it parses back.
  const nlohmann::json robot = c.to_json()["robot"];
  EXPECT_EQ(robot["joint_friction"], true);
  EXPECT_TRUE(parse_run_config(nlohmann::json{{"task", {{"name", "unplug"}}}, {"robot", robot}})
                  .robot.joint_friction);
  EXPECT_EQ(error_of(kBase + "robot: {joint_friction: 1}\n"),
            "robot.joint_friction: must be true or false, got 1");
}

TEST(ExperimentsConfig, EveryShippedConfigIsValidInBothModes) {
  // Every variant and sweep point of every config in experiments/ (the paper's five and the
  // ablations) is checked and planned, as `ilosa run` does before running anything.
  int configs = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(ILOSA_SOURCE_DIR) + "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    ++configs;
    for (const bool quick : {false, true}) {
      const std::string path = entry.path().string();
      SCOPED_TRACE(path + (quick ? " --quick" : ""));
      const ExperimentDefinition e = parse_experiment(read_yaml_file(path), path, quick);
      EXPECT_EQ(e.name, entry.path().stem().string());
      EXPECT_FALSE(plan_runs(e).empty());
    }
  }
  EXPECT_GE(configs, 9);
}

TEST(ExperimentsConfig, ErrorsNameTheFieldPathAndTheValue) {
  EXPECT_EQ(error_of(kBase + "variants: {prior-off: {learner: {add_point_threshold: 1.5}}}\n"),
            "variants.prior-off.learner.add_point_threshold: must be in (0, 1), got 1.5");
  EXPECT_EQ(error_of(kBase + "evaluation: {rollouts: 0}\n"),
            "evaluation.rollouts: must be an integer >= 1, got 0");
  EXPECT_EQ(error_of(kBase + "interaction: {duration_s: -1}\n"),
            "interaction.duration_s: must be in [0.01, 3600.0], got -1.0");
  EXPECT_EQ(error_of(kBase + "teacher: {demonstrations: two}\n"),
            "teacher.demonstrations: must be an integer >= 1, got \"two\"");
  EXPECT_EQ(error_of(kBase + "evaluation: {disturbance: {hold_s: 0.5}}\n"),
            "evaluation.disturbance.hold_s: must be <= period_s, got 0.5");
  EXPECT_EQ(error_of(kBase + "seeds: [1, 1]\n"), "seeds: must not repeat a seed, got [1,1]");
  EXPECT_EQ(error_of(kBase + "seeds: [1, -2]\n"),
            "seeds[1]: must be a non-negative integer, got -2");
  EXPECT_EQ(error_of("task: {name: unplug}\n"), "name: is required, got null");
  EXPECT_EQ(error_of("name: t\n"), "task: is required, got null");
  const std::string unknown = error_of(kBase + "evaluation: {rolouts: 3}\n");
  EXPECT_EQ(unknown.rfind("evaluation.rolouts: unknown key; known keys here: ", 0), 0u) << unknown;
  const std::string learner = error_of(kBase + "learner: {kernel: rbf}\n");
  EXPECT_EQ(learner.rfind("learner: ", 0), 0u) << learner;
  EXPECT_NE(learner.find("'kernel'"), std::string::npos) << learner;
  EXPECT_EQ(error_of(kBase + "learner: {preset: fancy}\n").rfind("learner.preset: ", 0), 0u);
  const std::string sweep = error_of(kBase + "sweep: {learner.add_point_threshold: [0.3, 2]}\n");
  EXPECT_EQ(sweep,
            "sweep.learner.add_point_threshold[1].learner.add_point_threshold: must be in "
            "(0, 1), got 2");
  EXPECT_EQ(error_of(kBase + "sweep: {learner.update_rule: []}\n"),
            "sweep.learner.update_rule: must be a non-empty list, or a mapping of level name to "
            "patch, got []");
  const std::string evaluation =
      error_of(kBase + "evaluation: {task_parameters: {release_force_n: 500}}\n");
  EXPECT_EQ(evaluation.rfind("evaluation.task_parameters: ", 0), 0u) << evaluation;
  EXPECT_NE(evaluation.find("release_force_n"), std::string::npos) << evaluation;
  EXPECT_EQ(error_of(kBase + "teacher: {profile: guru}\n").rfind("teacher.profile: ", 0), 0u);
  EXPECT_EQ(error_of(kBase + "teacher: {parameters: {patience: 2}}\n")
                .rfind("teacher.parameters.patience: unknown teacher profile field", 0),
            0u);
  EXPECT_EQ(error_of(kBase + "variants: {\"a b\": {}}\n"),
            "variants.a b: a variant name may use letters, digits, - _ ., got \"a b\"");
}

TEST(ExperimentsConfig, CountsAndNamesAreBoundedWhereTheConfigIsRead) {
  // 1e12 roll-outs used to wrap to -727379968 in an int and run no evaluation at all.
  EXPECT_EQ(error_of(kBase + "evaluation: {rollouts: 1000000000000}\n"),
            "evaluation.rollouts: must be an integer <= 1000, got 1000000000000");
  EXPECT_EQ(error_of(kBase + "seeds: {first: 1, count: 1000000000000}\n"),
            "seeds.count: must be an integer <= 100000, got 1000000000000");
  EXPECT_EQ(error_of(kBase + "interaction: {max_correction_rounds: 18446744073709551615}\n"),
            "interaction.max_correction_rounds: must be an integer <= 1000, got "
            "18446744073709551615");
  EXPECT_EQ(error_of(kBase + "teacher: {demonstrations: 21}\n"),
            "teacher.demonstrations: must be an integer <= 20, got 21");
  // The name is a folder under --out: it must not lead out of it.
  EXPECT_EQ(error_of("name: ../../escape\ntask: {name: unplug}\n"),
            "name: may use letters, digits, - _ . (not first: .), as a folder name, got "
            "\"../../escape\"");
  EXPECT_EQ(error_of("name: a/b\ntask: {name: unplug}\n").rfind("name: may use", 0), 0u);
}

TEST(ExperimentsYaml, RefusesBytesThatAreNotUtf8AndDocumentsTooDeepOrTooLarge) {
  try {
    parse_yaml("name: t\ntask: {name: unpl\xff}\n", "bad.yaml");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "bad.yaml: line 2 column 18: byte 0xff is not UTF-8 (save the file as UTF-8)");
  }
  EXPECT_NO_THROW(parse_yaml("name: \xc3\xa9t\xc3\xa9\n", "utf8.yaml"));  // "été"
  EXPECT_THAT([] { parse_yaml(std::string("a: {max_\x01\0_rounds: 1}\n", 22), "nul.yaml"); },
              ::testing::ThrowsMessage<InvalidInput>(
                  "nul.yaml: line 1 column 9: control character 0x01 is not allowed in a config"));
  const std::string deep =
      std::string(kMaxYamlNesting + 1, '[') + std::string(kMaxYamlNesting + 1, ']');
  try {
    parse_yaml(deep, "deep.yaml");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than the limit of 32"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_yaml(std::string(kMaxYamlBytes + 1, ' '), "large.yaml"), InvalidInput);
  // Aliases of aliases: 10^9 values from a few hundred bytes (this hung `ilosa run`).
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  try {
    parse_yaml(bomb, "bomb.yaml");
    ADD_FAILURE() << "the alias bomb was converted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("100000 values"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(parse_yaml("a: &a [1, 2]\nb: *a\nc: *a\n", "alias.yaml"));
}

TEST(ExperimentsConfig, QuickPatchAppliesOnlyInQuickMode) {
  const std::string yaml = kBase +
                           "seeds: [1, 2, 3]\ninteraction: {duration_s: 10}\n"
                           "quick: {seeds: [1], interaction: {duration_s: 2}}\n";
  const auto full = parse(yaml);
  const auto quick = parse(yaml, true);
  EXPECT_EQ(full.seeds.size(), 3u);
  EXPECT_EQ(quick.seeds.size(), 1u);
  EXPECT_DOUBLE_EQ(parse_run_config(full.run_part).interaction.duration_s, 10);
  EXPECT_DOUBLE_EQ(parse_run_config(quick.run_part).interaction.duration_s, 2);
  EXPECT_TRUE(quick.quick);
}

TEST(ExperimentsConfig, SetAtPathCreatesMappings) {
  nlohmann::json j = {{"a", {{"b", 1}}}};
  set_at_path(j, "a.c.d", 2);
  EXPECT_EQ(j["a"]["c"]["d"], 2);
  EXPECT_EQ(j["a"]["b"], 1);
  EXPECT_THROW(set_at_path(j, "a.b.x", 3), InvalidInput);
  EXPECT_THROW(set_at_path(j, "a..x", 3), InvalidInput);
}

}  // namespace
}  // namespace ilosa::experiments

namespace ilosa::experiments {
namespace {

// The learner's field errors come under the learner section's path with the field the learner
// names (carried by learners::InvalidField, not read back out of the message); its other
// messages (a rule between fields, an unknown key) come whole under the section's path.
TEST(ExperimentConfig, LearnerErrorsComeUnderTheLearnerSectionsPath) {
  EXPECT_EQ(error_of(kBase + "learner: {inducing: 0}\n"), "learner.inducing: must be >= 1, got 0");
  EXPECT_EQ(error_of(kBase + "learner: {inducing: 2.5}\n"),
            "learner.inducing: must be an integer, got 2.5");
  EXPECT_EQ(error_of(kBase + "learner: {update_rule: pseudo-inversee}\n")
                .rfind("learner.update_rule: must be one of ", 0),
            0u);
  EXPECT_EQ(error_of(kBase + "learner: {min_stiffness_increment_n_per_m: 5, "
                             "max_stiffness_increment_n_per_m: 1}\n"),
            "learner.min_stiffness_increment_n_per_m: (5) must be <= "
            "max_stiffness_increment_n_per_m (1)");
  EXPECT_EQ(error_of(kBase + "learner: {min_stiffness_n_per_m: 900}\n")
                .rfind("learner: learner config: need min_stiffness_n_per_m <= ", 0),
            0u);
  EXPECT_EQ(error_of(kBase + "learner: {unknown_field: 1}\n")
                .rfind("learner: learner config: unknown key 'unknown_field'", 0),
            0u);
}

}  // namespace
}  // namespace ilosa::experiments
