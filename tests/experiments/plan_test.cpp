// Expansion of an experiment into runs (variant × sweep point × seed), shards, and the
// summary and merge of result directories, on synthetic run records.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/yaml_json.hpp"
#include "test_paths.hpp"

namespace ilosa::experiments {
namespace {

namespace fs = std::filesystem;

const char* kSweepYaml =
    "name: s\ntask: {name: unplug}\nseeds: [5, 7]\n"
    "variants: {b: {teacher: {demonstrations: 3}}, a: {}}\n"
    "sweep: {learner.update_rule: [pseudo-inverse, kernel-scaled], learner.stabilizer: "
    "[none, variance-gradient]}\n";

ExperimentDefinition sweep_experiment() {
  return parse_experiment(parse_yaml(kSweepYaml, "s.yaml"), "s.yaml");
}

TEST(ExperimentsPlan, ExpandsVariantsTimesSweepTimesSeedsInOneOrder) {
  const auto runs = plan_runs(sweep_experiment());
  ASSERT_EQ(runs.size(), 2u * 4u * 2u);
  // Variants sorted by name, the sweep axes sorted by path, the last axis fastest, then seeds.
  EXPECT_EQ(runs[0].id(), "a+stabilizer=none+update_rule=pseudo-inverse/seed-5");
  EXPECT_EQ(runs[1].id(), "a+stabilizer=none+update_rule=pseudo-inverse/seed-7");
  EXPECT_EQ(runs[2].id(), "a+stabilizer=none+update_rule=kernel-scaled/seed-5");
  EXPECT_EQ(runs[4].id(), "a+stabilizer=variance-gradient+update_rule=pseudo-inverse/seed-5");
  EXPECT_EQ(runs[8].variant, "b");
  EXPECT_EQ(runs[8].config.teacher.demonstrations, 3);
  EXPECT_EQ(runs[0].config.teacher.demonstrations, 1);
  EXPECT_EQ(runs[2].config.learner.update_rule, "kernel-scaled");
  EXPECT_EQ(runs[0].config.learner.stabilizer, "none");
  EXPECT_EQ(runs[2].sweep_point["learner.update_rule"], "kernel-scaled");
  EXPECT_EQ(runs[1].seed_index, 1u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].index, i);
    ids.insert(runs[i].id());
  }
  EXPECT_EQ(ids.size(), runs.size());
  // Deterministic: the same document gives the same plan.
  const auto again = plan_runs(sweep_experiment());
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].id(), runs[i].id());
}

TEST(ExperimentsPlan, SweepsListRegressors) {
  const auto e = parse_experiment(
      parse_yaml("name: r\ntask: {name: unplug}\nlearner: {inducing: 32}\n"
                 "sweep: {learner.regressor: [exact, sparse-vfe, sparse-fitc, compact]}\n",
                 "r.yaml"),
      "r.yaml");
  const auto runs = plan_runs(e);
  ASSERT_EQ(runs.size(), 4u);
  std::set<std::string> regressors;
  for (const auto& run : runs) {
    regressors.insert(run.config.learner.regressor);
    EXPECT_EQ(run.config.learner.inducing, 32);
  }
  EXPECT_EQ(regressors, (std::set<std::string>{"compact", "exact", "sparse-fitc", "sparse-vfe"}));
  EXPECT_EQ(runs[0].id(), "default+regressor=exact/seed-1");
}

TEST(ExperimentsPlan, ShardsPartitionThePlan) {
  const auto runs = plan_runs(sweep_experiment());
  std::multiset<std::string> seen;
  for (int i = 0; i < 3; ++i) {
    const auto part = select_shard(runs, parse_shard(std::to_string(i) + "/3"));
    EXPECT_GE(part.size(), 5u);
    for (const auto& r : part) {
      EXPECT_EQ(r.index % 3, static_cast<std::size_t>(i));
      seen.insert(r.id());
    }
  }
  EXPECT_EQ(seen.size(), runs.size());
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), runs.size());
  for (const char* bad : {"3/3", "-1/2", "1", "a/b", "1/0", "1/2x", "/2"})
    EXPECT_THROW(parse_shard(bad), InvalidInput) << bad;
}

TEST(ExperimentsPlan, LabelsAreSafeFileNames) {
  EXPECT_EQ(label_of("rbf(0.1)*const"), "rbf_0.1__const");
  EXPECT_EQ(label_of(0.25), "0.25");
  EXPECT_EQ(label_of(".."), "_..");
  const std::string long_label = label_of(std::string(60, 'k'));
  EXPECT_EQ(long_label.size(), 40u);
  EXPECT_NE(long_label, label_of(std::string(61, 'k')));
}

RunRecord record(const std::string& group, std::uint64_t seed, double goal_error, bool success) {
  RunRecord r;
  r.group = group;
  r.variant = group;
  r.seed = seed;
  r.id = group + "/seed-" + std::to_string(seed);
  r.metrics["goal_error_m"] = goal_error;
  r.metrics["success_rate"] = success ? 1 : 0;
  return r;
}

TEST(ExperimentsSummary, MeanAndSampleStdPerGroupSkippingFailedRuns) {
  std::vector<RunRecord> records = {record("on", 1, 0.01, true), record("on", 2, 0.03, true),
                                    record("off", 1, 0.5, false), record("off", 2, 0.1, true)};
  RunRecord failed = record("off", 3, 99, true);
  failed.ok = false;
  failed.error = "boom";
  records.push_back(failed);
  records[3].metrics["consistency_m"] = std::numeric_limits<double>::quiet_NaN();
  const Summary s = summarize(records, "x", 6);
  EXPECT_EQ(s.runs_found, 5);
  const auto& on = s.groups.at("on");
  EXPECT_EQ(on.runs, 2);
  EXPECT_NEAR(on.metrics.at("goal_error_m").mean, 0.02, 1e-15);
  EXPECT_NEAR(on.metrics.at("goal_error_m").std, std::sqrt(2e-4), 1e-15);  // (0.01² + 0.01²)/1
  EXPECT_DOUBLE_EQ(on.metrics.at("success_rate").mean, 1);
  const auto& off = s.groups.at("off");
  EXPECT_EQ(off.failed, 1);
  EXPECT_NEAR(off.metrics.at("goal_error_m").mean, 0.3, 1e-15);
  EXPECT_DOUBLE_EQ(off.metrics.at("success_rate").mean, 0.5);
  EXPECT_EQ(off.metrics.at("consistency_m").n, 0u);
  // JSON round trip (NaN as null).
  const Summary back = Summary::from_json(s.to_json(), "mem");
  EXPECT_EQ(back.groups.at("off").metrics.at("goal_error_m").n, 2u);
  EXPECT_TRUE(std::isnan(back.groups.at("off").metrics.at("consistency_m").mean));
  EXPECT_FALSE(s.to_json()["complete"].get<bool>());
}

// A result directory with the manifest of kSweepYaml and the given records.
void write_results(const std::string& dir, const std::vector<RunRecord>& records) {
  const auto experiment = sweep_experiment();
  write_file_atomically(dir + "/experiment.json",
                        experiment_manifest(experiment, plan_runs(experiment)).dump());
  for (const auto& r : records) {
    fs::create_directories(dir + "/" + r.id);
    write_run_record(dir + "/" + r.id + "/metrics.json", r);
    write_file_atomically(dir + "/" + r.id + "/timeseries.csv", "t\n0\n");
  }
}

TEST(ExperimentsMerge, CombinesShardsAndRejectsConflicts) {
  const std::string a = testing::temp_dir("merge_a"), b = testing::temp_dir("merge_b"),
                    out = testing::temp_dir("merge_out");
  write_results(a, {record("g", 5, 0.1, true)});
  write_results(b, {record("g", 7, 0.3, true), record("h", 5, 1.0, false)});
  const Summary s = merge_results({a, b}, out);
  EXPECT_EQ(s.runs_found, 3);
  EXPECT_EQ(s.runs_expected, 16);
  EXPECT_NEAR(s.groups.at("g").metrics.at("goal_error_m").mean, 0.2, 1e-15);
  EXPECT_TRUE(fs::exists(out + "/g/seed-7/timeseries.csv"));
  const Summary read = read_summary(out + "/summary.json");
  EXPECT_EQ(read.groups.at("h").runs, 1);
  // Merging into one of the inputs, and merging the same run twice, are fine.
  EXPECT_EQ(merge_results({a, b, out}, a).runs_found, 3);
  // The same run with a different result is an error.
  const std::string c = testing::temp_dir("merge_c");
  write_results(c, {record("g", 7, 0.9, true)});
  EXPECT_THROW(merge_results({c}, out), InvalidInput);
  // A directory of another experiment is an error.
  const std::string d = testing::temp_dir("merge_d");
  write_file_atomically(d + "/experiment.json",
                        R"({"format":"ilosa-experiment","version":1,"name":"z","quick":false,
                            "document":{"name":"z"},"runs":[]})");
  EXPECT_THROW(merge_results({d}, out), InvalidInput);
  EXPECT_THROW(merge_results({testing::temp_dir("merge_empty")}, out), InvalidInput);
}

TEST(ExperimentsMerge, FailedMergeWritesNothing) {
  const std::string a = testing::temp_dir("merge_fail_a"), c = testing::temp_dir("merge_fail_c");
  write_results(a, {record("g", 5, 0.1, true), record("g", 7, 0.3, true)});
  write_results(c, {record("g", 7, 0.9, true)});
  // The second input is not a result directory: the new output folder is not even created.
  const std::string fresh = testing::temp_dir("merge_fail_out") + "/new";
  EXPECT_THROW(merge_results({a, testing::temp_dir("merge_fail_empty")}, fresh), InvalidInput);
  EXPECT_FALSE(fs::exists(fresh));
  // Two inputs disagree on run g/seed-7: none of the runs is copied, not even g/seed-5.
  EXPECT_THROW(merge_results({a, c}, fresh), InvalidInput);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_THROW(merge_results({c, a}, fresh), InvalidInput);
  EXPECT_FALSE(fs::exists(fresh));
}

TEST(ExperimentsResultFiles, RunRecordRoundTripAndBadFiles) {
  RunRecord r = record("g", 3, 0.25, true);
  r.config = {{"task", "unplug"}};
  r.sweep_point = {{"learner.stabilizer", "none"}};
  const std::string dir = testing::temp_dir("record");
  write_run_record(dir + "/m.json", r);
  const RunRecord back = read_run_record(dir + "/m.json");
  EXPECT_EQ(back.id, r.id);
  EXPECT_EQ(back.sweep_point, r.sweep_point);
  EXPECT_DOUBLE_EQ(back.metrics.at("goal_error_m"), 0.25);
  write_file_atomically(dir + "/bad.json", R"({"format":"ilosa-run","version":2})");
  EXPECT_THROW(read_run_record(dir + "/bad.json"), InvalidInput);
  write_file_atomically(dir + "/trunc.json", R"({"format":"ilosa-run",)");
  EXPECT_THROW(read_run_record(dir + "/trunc.json"), InvalidInput);
}

}  // namespace
}  // namespace ilosa::experiments
