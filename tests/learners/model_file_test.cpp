// Save → load → identical commands; every malformed model file is rejected without a crash.
#include <fstream>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "temp_files.hpp"

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "learner_fixtures.hpp"
#include "learners/model_file.hpp"

namespace ilosa::learners {
namespace {

using nlohmann::json;

std::unique_ptr<IlosaLearner> corrected_learner(int joints) {
  LearnerConfig config = testing::fixed_kernel_config(testing::kShortKernel);
  config.update_rule = "pseudo-inverse";
  auto learner = std::make_unique<IlosaLearner>(config);
  learner->train(build_training_set({testing::arc_demonstration(40, joints)}, 2));
  Command c = learner->make_command();
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d x(0.6 + 0.01 * i, 0.002 * i, 0.3);
    learner->command(x, {1, 0, 0, 0}, c);
    learner->correct(x, {0.4, -0.3, 0.8}, i == 29);
  }
  return learner;
}

void expect_same_commands(IlosaLearner& a, IlosaLearner& b) {
  Command ca = a.make_command(), cb = b.make_command();
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d x(0.3 + 0.01 * i, -0.05 + 0.005 * i, 0.3 + 0.001 * i);
    a.command(x, {1, 0, 0, 0}, ca);
    b.command(x, {1, 0, 0, 0}, cb);
    EXPECT_LT((ca.attractor_distance_m - cb.attractor_distance_m).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((ca.stiffness_n_per_m - cb.stiffness_n_per_m).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_NEAR(ca.variance, cb.variance, 1e-15);
    EXPECT_LT((ca.stabilizing_force_n - cb.stabilizing_force_n).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_TRUE(ca.orientation.isApprox(cb.orientation, 1e-15));
    EXPECT_EQ(ca.gripper_width_m, cb.gripper_width_m);
    ASSERT_EQ(ca.nullspace_configuration_rad.size(), cb.nullspace_configuration_rad.size());
    if (ca.nullspace_configuration_rad.size() > 0) {
      EXPECT_LT(
          (ca.nullspace_configuration_rad - cb.nullspace_configuration_rad).cwiseAbs().maxCoeff(),
          1e-10);
    }
    EXPECT_NEAR(ca.nullspace_stiffness_nm_per_rad, cb.nullspace_stiffness_nm_per_rad, 1e-10);
  }
}

TEST(ModelFile, SaveLoadGivesIdenticalCommands) {
  for (int joints : {0, 7}) {
    auto learner = corrected_learner(joints);
    const std::string path = testing::temp_path("learner_model_test.json");
    save_model(*learner, path);
    auto loaded = load_model(path);
    EXPECT_EQ(loaded->size(), learner->size());
    EXPECT_EQ(loaded->counters().feedback_steps, learner->counters().feedback_steps);
    EXPECT_EQ(loaded->counters().additions, learner->counters().additions);
    EXPECT_EQ(loaded->stabilizer_gain(), learner->stabilizer_gain());
    EXPECT_EQ(loaded->config().update_rule, "pseudo-inverse");
    EXPECT_EQ(model_to_json(*loaded), model_to_json(*learner));
    expect_same_commands(*learner, *loaded);
  }
}

std::string load_error(const std::string& contents) {
  const std::string path = testing::temp_path("learner_model_bad.json");
  write_file_atomically(path, contents);
  try {
    load_model(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, RejectsEveryMalformedFile) {
  auto learner = corrected_learner(7);
  const json good = model_to_json(*learner);
  const std::string text = good.dump();
  // Truncated anywhere.
  for (std::size_t cut :
       {std::size_t{0}, std::size_t{1}, text.size() / 3, text.size() / 2, text.size() - 1})
    EXPECT_NE(load_error(text.substr(0, cut)), "") << "cut at " << cut;
  using Edit = std::function<void(json&)>;
  const std::vector<std::pair<std::string, Edit>> edits = {
      {"format", [](json& d) { d["format"] = "something-else"; }},
      {"version 2", [](json& d) { d["version"] = kModelVersion + 1; }},
      {"version 0", [](json& d) { d["version"] = 0; }},
      {"version text", [](json& d) { d["version"] = "1"; }},
      {"no config", [](json& d) { d.erase("config"); }},
      {"bad config", [](json& d) { d["config"]["add_point_threshold"] = 3; }},
      {"unknown config key", [](json& d) { d["config"]["thetaa"] = 3; }},
      {"no database", [](json& d) { d.erase("database"); }},
      {"short row",
       [](json& d) {
         d["database"]["positions"][3] = json::array({0.1, 0.2});
       }},
      {"string value", [](json& d) { d["database"]["attractor_targets"][0][1] = "x"; }},
      {"missing rows", [](json& d) { d["database"]["stiffness_targets"].erase(0); }},
      {"gripper size", [](json& d) { d["database"]["gripper"].erase(0); }},
      {"bad quaternion",
       [](json& d) {
         d["database"]["orientations"][2] = json::array({1, 1, 0, 0});
       }},
      {"kernel spec", [](json& d) { d["attractor_kernel"] = "rbf(("; }},
      {"theta mismatch", [](json& d) { d["theta"][0] = d["theta"][0].get<double>() + 0.1; }},
      {"theta size", [](json& d) { d["theta"].erase(0); }},
      {"gain", [](json& d) { d["stabilizer_gain"] = -1; }},
      {"counters", [](json& d) { d["counters"]["additions"] = 1000; }},
      {"negative counter", [](json& d) { d["counters"]["feedback_steps"] = -1; }},
      {"nullspace joints", [](json& d) { d["nullspace"]["joints"].erase(0); }},
      {"nullspace kernel", [](json& d) { d["nullspace"].erase("kernel"); }},
      {"not an object",
       [](json& d) {
         d = json::array({1, 2});
       }},
  };
  for (const auto& [what, edit] : edits) {
    json bad = good;
    edit(bad);
    EXPECT_NE(load_error(bad.dump()), "") << what;
  }
  EXPECT_THAT(load_error([&] {
                json d = good;
                d["version"] = 99;
                return d.dump();
              }()),
              ::testing::HasSubstr("version 99 is not supported"));
  EXPECT_EQ(load_error(text), "");  // the unedited document loads
}

}  // namespace
}  // namespace ilosa::learners
