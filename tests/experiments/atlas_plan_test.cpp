// Named sweep levels, skip rules, the tidy runs.csv and the Slurm batch files (scripts, array
// lists, missing shards, dry runs and resumed submissions with a recording sbatch), and the
// plan of the shipped experiments/atlas.yaml.
#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"
#include "experiments/runs_table.hpp"
#include "experiments/slurm_batch.hpp"
#include "experiments/yaml_json.hpp"
#include "test_paths.hpp"

namespace ilosa::experiments {
namespace {

namespace fs = std::filesystem;

const char* kFactorYaml =
    "name: f\ntask: {name: unplug}\nseeds: [1, 2]\n"
    "variants: {unplug: {}, push: {task: {name: push-box}}}\n"
    "sweep:\n"
    "  kernel:\n"
    "    rbf: {learner: {attractor_kernel: ilosa-2022}}\n"
    "    wendland: {learner: {attractor_kernel: 'const*wendland(ard,length_scale=0.3)+white'}}\n"
    "  learner.regressor: [exact, compact]\n"
    "skip:\n"
    "  - reason: compact needs a compact kernel\n"
    "    when: {learner.regressor: compact}\n"
    "    unless: {kernel: wendland}\n";

ExperimentDefinition parse_text(const std::string& text) {
  return parse_experiment(parse_yaml(text, "f.yaml"), "f.yaml");
}

TEST(AtlasPlan, NamedLevelsPatchTheRunAndLabelTheGroup) {
  const auto e = parse_text(kFactorYaml);
  ASSERT_EQ(e.sweep.size(), 2u);
  EXPECT_TRUE(e.sweep[0].named());
  EXPECT_EQ(e.sweep[0].level_names, (std::vector<std::string>{"rbf", "wendland"}));
  std::vector<SkippedGroup> skipped;
  const auto runs = plan_runs(e, &skipped);
  // 2 variants × (2 kernels × 2 regressors − rbf+compact) × 2 seeds.
  ASSERT_EQ(runs.size(), 2u * 3u * 2u);
  EXPECT_EQ(runs[0].id(), "push+kernel=rbf+regressor=exact/seed-1");
  EXPECT_EQ(runs[0].sweep_point["kernel"], "rbf");
  EXPECT_EQ(runs[0].config.learner.attractor_kernel, "ilosa-2022");
  EXPECT_EQ(runs[2].id(), "push+kernel=wendland+regressor=exact/seed-1");
  EXPECT_NE(runs[2].config.learner.attractor_kernel.find("wendland"), std::string::npos);
  EXPECT_EQ(runs[4].config.learner.regressor, "compact");
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, i);
  ASSERT_EQ(skipped.size(), 2u);  // once per variant
  EXPECT_EQ(skipped[0].group, "push+kernel=rbf+regressor=compact");
  EXPECT_EQ(skipped[0].reason, "compact needs a compact kernel");
  for (const auto& run : runs)
    EXPECT_FALSE(run.sweep_point["kernel"] == "rbf" &&
                 run.sweep_point["learner.regressor"] == "compact");
}

TEST(AtlasPlan, SkipRulesMatchWhenAndNotUnless) {
  SkipRule rule;
  rule.reason = "r";
  rule.when["a"] = {"x", "y"};
  rule.unless["b"] = {1};
  EXPECT_TRUE(rule.matches("v", {{"a", "x"}, {"b", 2}}));
  EXPECT_TRUE(rule.matches("v", {{"a", "y"}, {"b", 2}}));
  EXPECT_FALSE(rule.matches("v", {{"a", "x"}, {"b", 1}}));
  EXPECT_FALSE(rule.matches("v", {{"a", "z"}, {"b", 2}}));
  SkipRule by_variant;
  by_variant.when["variant"] = {"insert"};
  EXPECT_TRUE(by_variant.matches("insert", nlohmann::json::object()));
  EXPECT_FALSE(by_variant.matches("unplug", nlohmann::json::object()));
}

void expect_error(const std::string& text, const std::string& needle) {
  try {
    parse_text(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(AtlasPlan, BadSkipRulesAndLevelsNameTheFieldAndValue) {
  const std::string base =
      std::string(kFactorYaml).substr(0, std::string(kFactorYaml).find("skip:"));
  expect_error(base + "skip: [{reason: r, when: {learner.regresor: compact}}]\n",
               "skip[0].when.learner.regresor: is not a sweep axis");
  expect_error(
      base + "skip: [{reason: r, when: {learner.regressor: compactt}}]\n",
      "skip[0].when.learner.regressor: is not one of this axis's values, got \"compactt\"");
  expect_error(base + "skip: [{when: {learner.regressor: compact}}]\n",
               "skip[0].reason: is required");
  expect_error(base + "skip: [{reason: r}]\n", "skip[0].when: is required");
  expect_error(base + "skip: {reason: r}\n", "skip: must be a list");
  expect_error(base + "skip: [{reason: r, when: {variant: insert}}]\n",
               "skip[0].when.variant: is not one of this axis's values");
  expect_error("name: f\ntask: {name: unplug}\nsweep: {kernel: {rbf: 3}}\n",
               "sweep.kernel.rbf: must be a mapping");
  expect_error(
      "name: f\ntask: {name: unplug}\nsweep: {kernel: {bad: {learner: {add_point_threshold: "
      "1.5}}}}\n",
      "sweep.kernel.bad.learner.add_point_threshold: must be in (0, 1), got 1.5");
  expect_error(base + "atlas: [1]\n", "atlas: must be a mapping");
}

TEST(AtlasPlan, TheShippedAtlasPlansEveryTaskAndItsQuickSlice) {
  const std::string path = std::string(ILOSA_SOURCE_DIR) + "/experiments/atlas.yaml";
  const auto full = read_experiment(path, false);
  std::vector<SkippedGroup> skipped;
  const auto runs = plan_runs(full, &skipped);
  std::set<std::string> tasks, kernels, rules, stabilizers, regressors;
  for (const auto& r : runs) {
    tasks.insert(r.config.task);
    kernels.insert(r.sweep_point["kernel"].get<std::string>());
    rules.insert(r.config.learner.update_rule);
    stabilizers.insert(r.config.learner.stabilizer);
    regressors.insert(r.config.learner.regressor);
    // The compact regressor only with the compact kernel, and the compact kernel only with it.
    EXPECT_EQ(r.config.learner.regressor == "compact", r.sweep_point["kernel"] == "wendland")
        << r.id();
  }
  EXPECT_EQ(tasks, (std::set<std::string>{"unplug", "push-box", "wipe-board", "insert-plug"}));
  EXPECT_EQ(kernels.size(), 5u);
  EXPECT_EQ(rules.size(), 3u);
  EXPECT_EQ(stabilizers.size(), 2u);
  EXPECT_EQ(regressors.size(), 4u);
  EXPECT_GE(full.seeds.size(), 3u);
  // 4 tasks × (4 non-compact kernels × 3 other regressors + wendland × compact) × 3 rules ×
  // 2 stabilisers × 3 seeds; skipped per task: 5 × 4 − 13 kernel-regressor pairs × 3 × 2.
  EXPECT_EQ(runs.size(), 4u * 13u * 6u * 3u);
  EXPECT_EQ(skipped.size(), 4u * 7u * 6u);
  // The skipped groups' labels hold the axes in alphabetical order:
  // "...+regressor=R+stabilizer=...".
  const auto regressor_of = [](const std::string& group) {
    const auto begin = group.find("regressor=");
    return group.substr(begin, group.find('+', begin) - begin);
  };
  std::set<std::string> wendland_regressors;
  for (const auto& s : skipped)
    if (s.group.find("kernel=wendland") != std::string::npos)
      wendland_regressors.insert(regressor_of(s.group));
  EXPECT_EQ(wendland_regressors, (std::set<std::string>{"regressor=exact", "regressor=sparse-fitc",
                                                        "regressor=sparse-vfe"}));
  const auto quick = plan_runs(read_experiment(path, true));
  std::set<std::string> quick_tasks;
  for (const auto& r : quick) {
    quick_tasks.insert(r.config.task);
    EXPECT_EQ(r.config.learner.regressor == "compact", r.sweep_point["kernel"] == "wendland")
        << r.id();
  }
  EXPECT_EQ(quick_tasks.size(), 4u);
  // 4 tasks × (rbf-ard + exact, wendland + compact) × 2 update rules.
  EXPECT_EQ(quick.size(), 16u);
}

RunRecord make_record(const std::string& group, std::uint64_t seed, const nlohmann::json& point) {
  RunRecord r;
  r.group = group;
  r.variant = "v";
  r.seed = seed;
  r.id = group + "/seed-" + std::to_string(seed);
  r.sweep_point = point;
  r.wall_s = 1.5;
  r.metrics["success_rate"] = 1;
  return r;
}

TEST(AtlasRunsCsv, OneRowPerRunWithEverySweepKeyAndMetric) {
  RunRecord a = make_record("v+k=a", 1, {{"kernel", "a,b"}, {"learner.rule", "x"}});
  a.metrics["goal_error_m"] = 0.25;
  RunRecord b = make_record("v+k=b", 2, {{"kernel", "b"}, {"learner.rule", "y"}});
  b.ok = false;
  b.error = "it said \"no\"";
  b.metrics.clear();
  const std::string csv = runs_csv({a, b});
  std::istringstream lines(csv);
  std::string header, first, second, extra;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_FALSE(std::getline(lines, extra));
  EXPECT_EQ(
      header,
      "id,group,variant,kernel,learner.rule,seed,status,wall_s,error,goal_error_m,success_rate");
  EXPECT_EQ(first, "v+k=a/seed-1,v+k=a,v,\"a,b\",x,1,ok,1.5,,0.25,1");
  EXPECT_EQ(second, "v+k=b/seed-2,v+k=b,v,b,y,2,failed,1.5,\"it said \"\"no\"\"\",,");
}

TEST(AtlasRunsCsv, WriteSummaryLeavesRunsCsvBesideIt) {
  const std::string dir = testing::temp_dir("runs_csv");
  const RunRecord a = make_record("g", 1, nlohmann::json::object());
  fs::create_directories(dir + "/g/seed-1");
  write_run_record(dir + "/g/seed-1/metrics.json", a);
  write_summary(dir);
  EXPECT_EQ(read_file(dir + "/runs.csv"), runs_csv({a}));
}

TEST(AtlasSlurm, ArrayListsAndOptionChecks) {
  EXPECT_EQ(array_index_list({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_index_list({7, 0, 2, 3, 5, 8}), "0,2-3,5,7-8");
  EXPECT_EQ(array_index_list({4}), "4");
  SlurmOptions o;
  for (const char* ok : {"01:00:00", "2-00:00:00", "30", "10:00", "1-12"}) {
    o.time = ok;
    EXPECT_NO_THROW(validate_slurm_options(o)) << ok;
  }
  o.time = "1h";
  EXPECT_THROW(validate_slurm_options(o), InvalidInput);
  o.time = "";
  o.partition = "gpu; rm -rf /";
  try {
    validate_slurm_options(o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("--partition"), std::string::npos);
  }
}

// A submission into `dir` with sbatch replaced by a recorder that hands out job ids 100, 101, …
// `queue` is what squeue lists (job ids, one a line).
struct Recorder {
  std::vector<std::string> commands;
  int next_id = 100;
  std::string queue;
  std::string operator()(const std::string& command) {
    commands.push_back(command);
    if (command.rfind("squeue", 0) == 0) return queue;
    if (command.rfind("scancel", 0) == 0) return "";
    return std::to_string(next_id++) + "\n";
  }
};

SlurmOptions slurm_options(const std::string& dir, const std::string& config) {
  SlurmOptions o;
  o.config = config;
  o.out_dir = dir;
  o.array_size = 4;
  o.partition = "batch";
  o.time = "00:30:00";
  o.ilosa_program = "/opt/ilosa/bin/ilosa";
  return o;
}

TEST(AtlasSlurm, SubmitsAnArrayAndAnAfterokMergeAndResumesOnlyMissingShards) {
  const std::string dir = testing::temp_dir("slurm");
  const std::string config = dir + "/f.yaml";
  write_file_atomically(config, kFactorYaml);
  const auto e = read_experiment(config);
  const auto runs = plan_runs(e);  // 12 runs, 4 shards of 3
  std::ostringstream out;

  // A dry run writes the scripts and calls nothing.
  SlurmOptions dry = slurm_options(dir + "/res", config);
  dry.dry_run = true;
  auto s = submit_sweep_to_slurm(e, dry, out);
  EXPECT_TRUE(s.array_job_id.empty());
  EXPECT_EQ(s.shards, (std::vector<int>{0, 1, 2, 3}));
  const std::string array = read_file(dir + "/res/slurm/array.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=0-3\n"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --partition=batch\n"), std::string::npos);
  EXPECT_NE(array.find("#SBATCH --time=00:30:00\n"), std::string::npos);
  EXPECT_NE(array.find("--shard \"$SLURM_ARRAY_TASK_ID/4\""), std::string::npos);
  EXPECT_NE(array.find("'/opt/ilosa/bin/ilosa' sweep"), std::string::npos);
  EXPECT_NE(array.find("/res/slurm/logs/shard-%A_%a.out"), std::string::npos);
  // A failed shard still ends its task with 0 after recording its outcome: the afterok merge
  // runs and lists the shard's runs as missing.
  EXPECT_NE(array.find("/res/slurm/outcomes'/shard-\"$SLURM_ARRAY_TASK_ID\".json"),
            std::string::npos)
      << array;
  EXPECT_EQ(array.substr(array.size() - 7), "exit 0\n");
  const std::string merge = read_file(dir + "/res/slurm/merge.sbatch");
  EXPECT_NE(merge.find("for shard in '" + fs::absolute(dir).string() + "/res/shards'/*; do"),
            std::string::npos)
      << merge;
  EXPECT_NE(merge.find(" merge \"${shards[@]}\" --out"), std::string::npos) << merge;
  EXPECT_EQ(merge.find(" atlas "), std::string::npos);  // no atlas section in this config
  EXPECT_EQ(read_file(dir + "/res/slurm/config.yaml"), kFactorYaml);
  EXPECT_NE(out.str().find("dry run"), std::string::npos);

  // The real submission: the array, then the merge with afterok on the array's id and the
  // fallback merge with afternotok, both cancelled by Slurm once their dependency cannot hold.
  Recorder recorder;
  SlurmOptions real = slurm_options(dir + "/res", config);
  real.run_command = std::ref(recorder);
  s = submit_sweep_to_slurm(e, real, out);
  ASSERT_EQ(recorder.commands.size(), 3u);
  EXPECT_NE(recorder.commands[0].find("sbatch --parsable '"), std::string::npos);
  EXPECT_NE(recorder.commands[1].find("--kill-on-invalid-dep=yes --dependency=afterok:100 "),
            std::string::npos);
  EXPECT_NE(recorder.commands[1].find("merge.sbatch' afterok"), std::string::npos);
  EXPECT_NE(recorder.commands[2].find("--kill-on-invalid-dep=yes --dependency=afternotok:100 "),
            std::string::npos);
  EXPECT_EQ(s.array_job_id, "100");
  EXPECT_EQ(s.merge_job_id, "101");
  EXPECT_EQ(s.fallback_merge_job_id, "102");
  EXPECT_NE(out.str().find("merge job 101 (afterok:100); if a task is killed"), std::string::npos);
  // A second plain submission into the same directory is refused.
  EXPECT_THROW(submit_sweep_to_slurm(e, real, out), InvalidInput);

  // Shards 0, 2 and 3 finished (their runs in shards/I or already merged), shard 1 lost one run.
  for (const auto& run : runs) {
    const int shard = static_cast<int>(run.index % 4);
    if (shard == 1 && run.index == 5) continue;
    const std::string base =
        shard == 3 ? dir + "/res" : dir + "/res/shards/" + std::to_string(shard);
    fs::create_directories(base + "/" + run.id());
    write_file_atomically(base + "/" + run.id() + "/metrics.json", "{}");
  }
  EXPECT_EQ(missing_shards(e, dir + "/res", 4), (std::vector<int>{1}));
  SlurmOptions resume = real;
  resume.resume = true;
  resume.array_size = 0;  // taken from the first submission
  // While the first array is still in the queue, resuming would run its shards twice.
  recorder.queue = "7\n100\n101\n102\n";
  EXPECT_THROW(submit_sweep_to_slurm(e, resume, out), InvalidInput);
  // The array is gone but a merge still waits (a site that keeps jobs whose dependency cannot
  // hold): it is cancelled.
  recorder.queue = "7\n102\n";
  s = submit_sweep_to_slurm(e, resume, out);
  EXPECT_NE(std::find(recorder.commands.begin(), recorder.commands.end(), "scancel 102"),
            recorder.commands.end());
  EXPECT_EQ(std::find(recorder.commands.begin(), recorder.commands.end(), "scancel 101"),
            recorder.commands.end());
  recorder.queue = "";
  EXPECT_EQ(s.shards, (std::vector<int>{1}));
  EXPECT_NE(read_file(dir + "/res/slurm/array.sbatch").find("#SBATCH --array=1\n"),
            std::string::npos);
  EXPECT_NE(read_file(dir + "/res/slurm/array.sbatch").find("/4\""), std::string::npos);
  EXPECT_NE(recorder.commands[recorder.commands.size() - 2].find("afterok:103 "),
            std::string::npos);
  EXPECT_NE(recorder.commands.back().find("afternotok:103 "), std::string::npos);
  const auto record = nlohmann::json::parse(read_file(dir + "/res/slurm/submission.json"));
  EXPECT_EQ(record["submissions"].size(), 2u);
  EXPECT_EQ(record["array_size"], 4);
  // Resuming with another array size, or another config, is refused.
  resume.array_size = 3;
  EXPECT_THROW(submit_sweep_to_slurm(e, resume, out), InvalidInput);
  resume.array_size = 0;
  const auto other = read_experiment(config, /*quick=*/false);
  ExperimentDefinition changed = other;
  changed.document["seeds"] = {9};
  EXPECT_THROW(submit_sweep_to_slurm(changed, resume, out), InvalidInput);
  // Nothing missing: nothing submitted.
  fs::create_directories(dir + "/res/shards/1/" + runs[5].id());
  write_file_atomically(dir + "/res/shards/1/" + runs[5].id() + "/metrics.json", "{}");
  const auto sbatch_calls = [&] {
    return std::count_if(recorder.commands.begin(), recorder.commands.end(),
                         [](const std::string& c) { return c.rfind("sbatch", 0) == 0; });
  };
  const auto calls = sbatch_calls();
  s = submit_sweep_to_slurm(e, resume, out);
  EXPECT_TRUE(s.shards.empty());
  EXPECT_EQ(sbatch_calls(), calls);
}

TEST(AtlasSlurm, TheMergeJobWritesTheAtlasReportForAnAtlasConfig) {
  const std::string dir = testing::temp_dir("slurm_atlas");
  const std::string config = std::string(ILOSA_SOURCE_DIR) + "/experiments/atlas.yaml";
  const auto e = read_experiment(config, true);
  SlurmOptions o = slurm_options(dir, config);
  o.quick = true;
  o.dry_run = true;
  o.array_size = 0;
  std::ostringstream out;
  const auto s = submit_sweep_to_slurm(e, o, out);
  EXPECT_EQ(s.array_size, 16);  // min(runs, 32)
  const std::string merge = read_file(dir + "/slurm/merge.sbatch");
  EXPECT_NE(merge.find(" atlas --config '" + fs::absolute(dir).string() +
                       "/slurm/config.yaml' --quick --out"),
            std::string::npos)
      << merge;
  EXPECT_NE(merge.find("--report-only"), std::string::npos);
}

}  // namespace
}  // namespace ilosa::experiments
