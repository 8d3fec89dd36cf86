// `ilosa run`, `ilosa sweep` and `ilosa merge` end to end: one short quick-mode run per task
// checking the files and keys a run writes, a two-shard sweep merged, and bad input exit codes.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using ilosa::experiments::testing::temp_dir;

const std::string kConfigs = std::string(ILOSA_SOURCE_DIR) + "/experiments/";

int run(const std::string& arguments) {
  const std::string command = std::string(ILOSA_EXE) + " " + arguments + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(ilosa::read_file(path));
}

// Checks one run directory: metrics.json with the required keys, the time series columns, the
// model file.
void expect_run_files(const std::string& dir, const std::vector<std::string>& extra_keys) {
  ASSERT_TRUE(fs::exists(dir + "/metrics.json")) << dir;
  const auto record = read_json(dir + "/metrics.json");
  EXPECT_EQ(record["format"], "ilosa-run");
  EXPECT_EQ(record["status"], "ok") << record.value("error", "");
  // The keys other programs read (names are contracts): every run has the policy's fingerprint
  // and the speed fidelity of its evaluation.
  std::vector<std::string> keys = {
      "success_rate",        "goal_error_m",        "feedback_time_s",     "demo_time_s",
      "correction_rounds",   "data_efficiency",     "demo_peak_speed_mps", "demo_mean_speed_mps",
      "eval_peak_speed_mps", "eval_mean_speed_mps", "policy_sha256"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  for (const auto& key : keys) EXPECT_TRUE(record["metrics"].contains(key)) << key << " in " << dir;
  EXPECT_GT(record["metrics"]["demo_time_s"].get<double>(), 0.5);
  EXPECT_EQ(record["metrics"]["policy_sha256"].get<std::string>().size(), 64u);
  EXPECT_GT(record["metrics"]["demo_peak_speed_mps"].get<double>(), 0.0);
  const auto series = ilosa::CsvTable::read(dir + "/timeseries.csv");
  EXPECT_GT(series.rows(), 100);
  for (const char* column : {"t", "q1", "q7", "x", "vx", "ax", "kx", "variance", "ux", "fx"})
    EXPECT_NO_THROW(series.column_index(column)) << column;
  if (record.contains("model_error")) {
    // The learners library refuses to write a model whose trained kernel value lies a rounding
    // error outside its bounds (reported to the lead); any other reason is a failure.
    EXPECT_NE(record["model_error"].get<std::string>().find("is outside its bounds"),
              std::string::npos)
        << record["model_error"];
  } else {
    const auto model = read_json(dir + "/model.json");
    EXPECT_EQ(model["format"], "ilosa-learner-model");
  }
}

void expect_summary(const std::string& out, const std::vector<std::string>& groups) {
  const auto summary = read_json(out + "/summary.json");
  EXPECT_EQ(summary["format"], "ilosa-experiment-summary");
  EXPECT_TRUE(summary["complete"].get<bool>());
  for (const auto& g : groups) {
    ASSERT_TRUE(summary["variants"].contains(g)) << g;
    const auto& m = summary["variants"][g]["metrics"];
    for (const char* key : {"success_rate", "goal_error_m", "feedback_time_s", "demo_time_s"}) {
      ASSERT_TRUE(m.contains(key)) << key;
      EXPECT_TRUE(m[key].contains("mean") && m[key].contains("std")) << key;
    }
  }
}

TEST(ExperimentsCli, QuickRunOfUnplug) {
  const std::string out = temp_dir("cli_a");
  ASSERT_EQ(run("run " + kConfigs + "A-unplug.yaml --quick --out " + out), 0);
  expect_run_files(out + "/one-demo/seed-1", {"released"});
  expect_summary(out, {"one-demo"});
}

TEST(ExperimentsCli, QuickRunOfPushBoxWithContactLoss) {
  const std::string out = temp_dir("cli_b");
  // Seed 2: seed 1's quick policy meets the box at 0.38 m/s and the collision reflex (51.7 N
  // of its 50) stops it before the box is taken away; the contact loss needs a push.
  ASSERT_EQ(run("run " + kConfigs + "B-push-box.yaml --quick --seed 2 --out " + out + " --jobs 2"),
            0);
  expect_run_files(out + "/variable-stiffness-contact-loss/seed-2",
                   {"peak_speed_after_contact_loss_mps", "contact_loss_at_s",
                    "speed_at_contact_loss_mps", "push_progress_at_contact_loss"});
  // Taken away half way through the push, while the box moved.
  const auto m = read_json(out + "/variable-stiffness-contact-loss/seed-2/metrics.json")["metrics"];
  EXPECT_NEAR(m["push_progress_at_contact_loss"].get<double>(), 0.5, 0.05);
  EXPECT_GT(m["box_speed_at_contact_loss_mps"].get<double>(), 0.02);
  expect_summary(out, {"variable-stiffness-contact-loss", "attractor-only-contact-loss"});
}

// A′: the two variants of a seed execute one taught policy, the prior switched at evaluation.
TEST(ExperimentsCli, QuickRunOfDisturbanceExecutesOnePolicyWithThePriorOnAndOff) {
  const std::string out = temp_dir("cli_a2");
  ASSERT_EQ(
      run("run " + kConfigs + "A2-unplug-disturbance.yaml --quick --out " + out + " --jobs 2"), 0);
  const auto on = read_json(out + "/prior-on/seed-1/metrics.json");
  const auto off = read_json(out + "/prior-off/seed-1/metrics.json");
  EXPECT_EQ(on["metrics"]["policy_sha256"], off["metrics"]["policy_sha256"]);
  EXPECT_EQ(on["metrics"]["database_size"], off["metrics"]["database_size"]);
  EXPECT_EQ(off["config"]["evaluation"]["stabilizer"], "none");
}

TEST(ExperimentsCli, QuickRunOfWipeBoard) {
  const std::string out = temp_dir("cli_c");
  ASSERT_EQ(run("run " + kConfigs + "C-wipe-board.yaml --quick --out " + out), 0);
  expect_run_files(out + "/free/seed-1", {"consistency_m", "loops_completed"});
  // loops.csv beside the run exactly when the roll-out made a turn about the loop centre.
  const auto m = read_json(out + "/free/seed-1/metrics.json")["metrics"];
  EXPECT_EQ(fs::exists(out + "/free/seed-1/loops.csv"),
            m.contains("turns_about_centre") && m["turns_about_centre"].get<double>() > 0);
  expect_summary(out, {"free"});
}

TEST(ExperimentsCli, QuickRunOfInsertPlugWithAnotherSeed) {
  const std::string out = temp_dir("cli_d");
  ASSERT_EQ(run("run " + kConfigs + "D-insert-plug.yaml --quick --seed 4 --out " + out), 0);
  expect_run_files(out + "/default/seed-4", {});
  const auto record = read_json(out + "/default/seed-4/metrics.json");
  EXPECT_EQ(record["config"]["teacher"]["profile_used"].get<std::string>().rfind("user-", 0), 0u);
  expect_summary(out, {"default"});
}

// The regressor ablation's quick mode: the exact and the sparse-vfe learner (M = 16) on unplug.
TEST(ExperimentsCli, QuickRunOfTheRegressorAblation) {
  const std::string out = temp_dir("cli_regressors");
  ASSERT_EQ(run("run " + kConfigs + "ablation-unplug-regressors.yaml --quick --out " + out), 0);
  for (const char* regressor : {"exact", "sparse-vfe"}) {
    const std::string dir = out + "/" + regressor + "/seed-1";
    expect_run_files(dir, {"released"});
    EXPECT_EQ(read_json(dir + "/metrics.json")["config"]["learner"]["regressor"], regressor);
    if (!fs::exists(dir + "/model.json")) continue;  // see expect_run_files
    const auto model = read_json(dir + "/model.json");
    EXPECT_EQ(model["config"]["regressor"], regressor);
    EXPECT_EQ(model.contains("inducing_inputs"), std::string(regressor) == "sparse-vfe");
    if (model.contains("inducing_inputs")) {
      EXPECT_EQ(model["inducing_inputs"].size(), 16u);
    }
  }
  expect_summary(out, {"exact", "sparse-vfe"});
}

TEST(ExperimentsCli, ShardedSweepMergesToTheWholeSweep) {
  const std::string dir = temp_dir("cli_sweep");
  // Two tiny groups (a sweep over the stabiliser) of the quick unplug config, one per shard.
  ilosa::write_file_atomically(dir + "/sweep.yaml",
                               ilosa::read_file(kConfigs + "A-unplug.yaml") +
                                   "sweep: {learner.stabilizer: [variance-gradient, none]}\n");
  ASSERT_EQ(run("sweep " + dir + "/sweep.yaml --quick --shard 0/2 --jobs 1 --out " + dir + "/s0"),
            0);
  ASSERT_EQ(run("sweep " + dir + "/sweep.yaml --quick --shard 1/2 --jobs 1 --out " + dir + "/s1"),
            0);
  EXPECT_FALSE(read_json(dir + "/s0/summary.json")["complete"].get<bool>());
  ASSERT_EQ(run("merge " + dir + "/s0 " + dir + "/s1 --out " + dir + "/all"), 0);
  const auto summary = read_json(dir + "/all/summary.json");
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_EQ(summary["runs_found"], 2);
  EXPECT_TRUE(summary["variants"].contains("one-demo+stabilizer=none"));
  EXPECT_TRUE(summary["variants"].contains("one-demo+stabilizer=variance-gradient"));
}

TEST(ExperimentsCli, BadInputIsExitCodeTwo) {
  const std::string dir = temp_dir("cli_bad");
  ilosa::write_file_atomically(dir + "/bad.yaml",
                               "name: bad\ntask: {name: unplug}\nevaluation: {rollouts: 0}\n");
  EXPECT_EQ(run("run " + dir + "/bad.yaml --out " + dir + "/o"), 2);
  ilosa::write_file_atomically(dir + "/task.yaml", "name: bad\ntask: {name: juggle}\n");
  EXPECT_EQ(run("run " + dir + "/task.yaml --out " + dir + "/o"), 2);
  ilosa::write_file_atomically(
      dir + "/param.yaml", "name: bad\ntask: {name: unplug, parameters: {release_force_n: -3}}\n");
  EXPECT_EQ(run("run " + dir + "/param.yaml --out " + dir + "/o"), 2);
  EXPECT_EQ(run("sweep " + kConfigs + "A-unplug.yaml --shard 2/2 --out " + dir + "/o"), 2);
  EXPECT_EQ(run("merge " + dir), 2);  // not a result directory
}

}  // namespace
