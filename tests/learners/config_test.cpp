#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "temp_files.hpp"

#include "common/errors.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "learners/config_field_error.hpp"
#include "learners/config_io.hpp"
#include "learners/learner_config.hpp"

namespace ilosa::learners {
namespace {

using ::testing::HasSubstr;

std::string error_of(const LearnerConfig& config) {
  try {
    config.validate();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(LearnerConfig, DefaultsAndPresetsAreValid) {
  EXPECT_NO_THROW(LearnerConfig{}.validate());
  EXPECT_NO_THROW(learner_preset("default").validate());
  EXPECT_NO_THROW(learner_preset("reference").validate());
}

TEST(LearnerConfig, DefaultsAreTheParameterTable) {
  const LearnerConfig c;
  EXPECT_EQ(c.min_stiffness_n_per_m, 0);
  EXPECT_EQ(c.max_stiffness_n_per_m, 2000);
  EXPECT_EQ(c.mean_stiffness_n_per_m, 600);
  EXPECT_EQ(c.max_stiffness_increment_n_per_m, 1400);
  EXPECT_EQ(c.attractor_distance_limit_m, 0.04);
  EXPECT_EQ(c.add_point_threshold, 0.4);
  EXPECT_EQ(c.stiffness_modulation_threshold, 0.99);
  EXPECT_EQ(c.max_stabilizing_force_n, 20);
  EXPECT_EQ(c.feedback_dead_band, 0.05);
  EXPECT_EQ(c.rotational_stiffness_nm_per_rad, 30);
  EXPECT_EQ(c.resampling_step, 2);
  EXPECT_EQ(c.recording_rate_hz, 10);
  EXPECT_EQ(c.control_rate_hz, 100);
}

TEST(LearnerConfig, ReferencePresetIsThePublicCode) {
  const LearnerConfig c = learner_preset("reference");
  EXPECT_EQ(c.update_rule, "kernel-scaled");
  EXPECT_TRUE(c.clip_pseudo_inverse);
  EXPECT_EQ(c.force_split, "one-sided");
  EXPECT_EQ(c.max_stiffness_target_n_per_m, 2000);
  EXPECT_FALSE(c.goal_labelling);
}

TEST(LearnerConfig, ErrorsNameTheFieldAndValue) {
  LearnerConfig c;
  c.mean_stiffness_n_per_m = -5;
  EXPECT_THAT(error_of(c), HasSubstr("mean_stiffness_n_per_m must be >= 0, got -5"));
  c = {};
  c.add_point_threshold = 1.2;
  EXPECT_THAT(error_of(c), HasSubstr("add_point_threshold must be in (0, 1), got 1.2"));
  c = {};
  c.stiffness_modulation_threshold = 0;
  EXPECT_THAT(error_of(c), HasSubstr("stiffness_modulation_threshold"));
  c = {};
  c.attractor_distance_limit_m = 0;
  EXPECT_THAT(error_of(c), HasSubstr("attractor_distance_limit_m must be > 0"));
  c = {};
  c.force_split = "sideways";
  EXPECT_THAT(error_of(c), HasSubstr("sideways"));
  c = {};
  c.resampling_step = 0;
  EXPECT_THAT(error_of(c), HasSubstr("resampling_step"));
  EXPECT_THROW(learner_preset("fancy"), InvalidInput);
}

TEST(ConfigIo, JsonRoundTripKeepsEveryField) {
  LearnerConfig c = learner_preset("reference");
  c.max_stabilizing_force_n = 12.5;
  c.optimizer_seed = 7;
  const LearnerConfig back = config_from_json(config_to_json(c));
  EXPECT_EQ(config_to_json(back), config_to_json(c));
}

TEST(ConfigIo, UnknownKeysAndWrongTypesAreErrors) {
  EXPECT_THROW(config_from_json(nlohmann::json{{"stiffnes", 1}}), InvalidInput);
  EXPECT_THROW(config_from_json(nlohmann::json{{"update_rule", 3}}), InvalidInput);
  EXPECT_THROW(config_from_json(nlohmann::json{{"resampling_step", 2.5}}), InvalidInput);
  EXPECT_THROW(config_from_json(nlohmann::json{{"add_point_threshold", 2.0}}), InvalidInput);
}

TEST(ConfigIo, RegressorKeysReadFromYamlAndJson) {
  const LearnerConfig defaults;
  EXPECT_EQ(defaults.regressor, "exact");
  EXPECT_EQ(defaults.inducing, 256);
  EXPECT_EQ(defaults.inducing_selection, "subsample");
  const std::string path = testing::temp_path("learner_config_regressor_test.yaml");
  std::ofstream(path)
      << "regressor: sparse-vfe\ninducing: 64\ninducing_selection: greedy-variance\n";
  const LearnerConfig c = read_config_file(path);
  EXPECT_EQ(c.regressor, "sparse-vfe");
  EXPECT_EQ(c.inducing, 64);
  EXPECT_EQ(c.inducing_selection, "greedy-variance");
  EXPECT_EQ(config_to_json(config_from_json(config_to_json(c))), config_to_json(c));
  std::ofstream(path) << "regressor: sparse-vfe\ninducing: lots\n";
  EXPECT_THAT([&] { read_config_file(path); },
              ::testing::ThrowsMessage<InvalidInput>(
                  HasSubstr("inducing has a value of the wrong type: 'lots'")));
  EXPECT_THAT(
      [&] {
        config_from_json(nlohmann::json{{"regressor", "dense"}});
      },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr(
          "regressor must be one of " + join_names(gp::regressor_names()) + ", got 'dense'")));
  EXPECT_THAT(
      [&] {
        config_from_json(nlohmann::json{{"inducing", -3}});
      },
      ::testing::ThrowsMessage<InvalidInput>(HasSubstr("inducing must be >= 1, got -3")));
}

TEST(ConfigIo, ReadsYamlOverAPreset) {
  const std::string path = testing::temp_path("learner_config_test.yaml");
  std::ofstream(path) << "update_rule: pseudo-inverse\nmax_stabilizing_force_n: 15\n";
  const LearnerConfig c = read_config_file(path, learner_preset("reference"));
  EXPECT_EQ(c.update_rule, "pseudo-inverse");
  EXPECT_EQ(c.max_stabilizing_force_n, 15);
  EXPECT_EQ(c.force_split, "one-sided");  // from the preset
  std::ofstream(path) << "theta: 0.4\n";
  EXPECT_THROW(read_config_file(path), InvalidInput);
  std::ofstream(path) << "add_point_threshold: abc\n";
  EXPECT_THROW(read_config_file(path), InvalidInput);
  std::ofstream(path) << "mean_stiffness_n_per_m: -1\n";
  EXPECT_THROW(read_config_file(path), InvalidInput);
  // Checked as text before yaml-cpp reads it (common/config_text.hpp).
  std::ofstream(path) << std::string("theta_\0: 1\n", 11);
  EXPECT_THAT([&] { read_config_file(path); },
              ::testing::ThrowsMessage<InvalidInput>("learner config " + path +
                                                     ": line 1 column 7: control character "
                                                     "0x00 is not allowed in a config"));
}

TEST(ConfigIo, AKeyThatIsAListOrMappingIsAnError) {
  // Found by learner_config_fuzzer: such a key escaped as yaml-cpp's own exception (exit 1).
  const std::string path = testing::temp_path("learner_config_key_test.yaml");
  std::ofstream(path) << "update_rule: pseudo-inverse\n[theta]: 0.4\n";
  EXPECT_THAT([&] { read_config_file(path); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("a key must be a field name")));
  std::ofstream(path) << "? {theta: 1}\n: 0.4\n";
  EXPECT_THAT([&] { read_config_file(path); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("line 1")));
}

}  // namespace
}  // namespace ilosa::learners

namespace ilosa::learners {
namespace {

TEST(LearnerConfig, AFieldErrorCarriesItsFieldAndRule) {
  LearnerConfig config;
  config.optimizer_restarts = -1;
  try {
    config.validate();
    FAIL() << "a negative optimizer_restarts was accepted";
  } catch (const InvalidField& e) {
    EXPECT_EQ(e.field(), "optimizer_restarts");
    EXPECT_EQ(e.rule(), "must be >= 0, got -1");
    EXPECT_STREQ(e.what(), "learner config: optimizer_restarts must be >= 0, got -1");
  }
}

}  // namespace
}  // namespace ilosa::learners
