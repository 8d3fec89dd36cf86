// The atlas's numbers on hand-made run records: heat-map cells, main effects with the spread
// over seeds, the ranking of combinations, skipped combinations, and the written report.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "experiments/yaml_json.hpp"
#include "report/atlas_figures.hpp"
#include "report/atlas_report.hpp"

namespace ilosa::report {
namespace {

using experiments::RunRecord;

const char* kAtlasYaml =
    "name: mini\ntask: {name: unplug}\nseeds: [1, 2]\n"
    "variants: {unplug: {}, push: {task: {name: push-box}}}\n"
    "sweep:\n"
    "  kernel: {k1: {learner: {attractor_kernel: ilosa-2022}}, k2: {learner: {attractor_kernel: "
    "ilosa}}}\n"
    "  learner.update_rule: [pseudo-inverse, kernel-scaled]\n"
    "  learner.stabilizer: [variance-gradient]\n"
    "skip: [{reason: k2 with kernel-scaled is not run, when: {kernel: k2, learner.update_rule: "
    "kernel-scaled}}]\n"
    "atlas: {heat_maps: [success_rate, goal_error_m]}\n";

experiments::ExperimentDefinition mini() {
  return experiments::parse_experiment(experiments::parse_yaml(kAtlasYaml, "mini.yaml"),
                                       "mini.yaml");
}

RunRecord run(const std::string& variant, const std::string& kernel, const std::string& rule,
              std::uint64_t seed, double success, double goal_error, double wall) {
  RunRecord r;
  r.variant = variant;
  r.group = variant + "+kernel=" + kernel + "+stabilizer=variance-gradient+update_rule=" + rule;
  r.id = r.group + "/seed-" + std::to_string(seed);
  r.seed = seed;
  r.sweep_point = {{"kernel", kernel},
                   {"learner.update_rule", rule},
                   {"learner.stabilizer", "variance-gradient"}};
  r.metrics = {{"success_rate", success}, {"goal_error_m", goal_error}};
  r.wall_s = wall;
  return r;
}

std::vector<RunRecord> records() {
  return {run("unplug", "k1", "pseudo-inverse", 1, 1, 0.01, 2),
          run("unplug", "k1", "pseudo-inverse", 2, 1, 0.03, 4),
          run("unplug", "k1", "kernel-scaled", 1, 0, 0.2, 1),
          run("unplug", "k1", "kernel-scaled", 2, 1, 0.1, 1),
          run("unplug", "k2", "pseudo-inverse", 1, 0, 0.5, 3),
          run("unplug", "k2", "pseudo-inverse", 2, 1, 0.02, 3)};
}

TEST(AtlasAnalysis, CellsMainEffectsAndRanking) {
  const auto a = analyse_atlas(mini(), records());
  ASSERT_EQ(a.factors.size(), 3u);
  EXPECT_EQ(a.factors[0].name, "kernel");
  EXPECT_EQ(a.factors[2].name, "update_rule");
  EXPECT_EQ(a.factors[2].levels, (std::vector<std::string>{"pseudo-inverse", "kernel-scaled"}));
  EXPECT_EQ(a.runs_expected, 2 * 3 * 2);
  EXPECT_EQ(a.runs_found, 6);
  ASSERT_EQ(a.skipped.size(), 2u);
  ASSERT_EQ(a.tasks.size(), 2u);
  EXPECT_EQ(a.tasks[0].task, "push");
  EXPECT_EQ(a.tasks[0].runs, 0);
  const AtlasTask& unplug = a.tasks[1];
  EXPECT_DOUBLE_EQ(unplug.wall_total_s, 14);
  const AtlasMetricView& success = unplug.metrics[0];
  ASSERT_EQ(success.metric, "success_rate");
  // Only kernel and update_rule have two levels: one pair.
  ASSERT_EQ(success.pairs.size(), 1u);
  const auto& pair = success.pairs[0];
  EXPECT_EQ(pair.row_factor, 0u);
  EXPECT_EQ(pair.col_factor, 2u);
  EXPECT_DOUBLE_EQ(pair.mean(0, 0), 1.0);    // k1, pseudo-inverse
  EXPECT_DOUBLE_EQ(pair.mean(0, 1), 0.5);    // k1, kernel-scaled
  EXPECT_DOUBLE_EQ(pair.mean(1, 0), 0.5);    // k2, pseudo-inverse
  EXPECT_TRUE(std::isnan(pair.mean(1, 1)));  // skipped
  EXPECT_EQ(pair.runs(1, 1), 0);
  // Main effect of the kernel on success: k1's per-seed means are 0.5 (seed 1) and 1 (seed 2).
  const auto& k1 = success.main_effects[0].levels[0];
  EXPECT_DOUBLE_EQ(k1.mean, 0.75);
  EXPECT_NEAR(k1.seed_sd, std::sqrt(0.125), 1e-15);
  EXPECT_EQ(k1.seeds, 2);
  EXPECT_EQ(k1.runs, 4);
  const auto& k2_error = unplug.metrics[1].main_effects[0].levels[1];
  EXPECT_DOUBLE_EQ(k2_error.mean, 0.26);
  // Ranking: success first (1.0 > 0.5), then goal error (k2 0.26 > k1-scaled 0.15 is worse).
  ASSERT_EQ(unplug.combinations.size(), 3u);
  EXPECT_EQ(unplug.combinations[0].levels[0], "k1");
  EXPECT_EQ(unplug.combinations[0].levels[2], "pseudo-inverse");
  EXPECT_DOUBLE_EQ(unplug.combinations[0].wall_mean_s, 3);
  EXPECT_EQ(unplug.combinations[1].levels[2], "kernel-scaled");
  EXPECT_EQ(unplug.combinations[2].levels[0], "k2");
}

TEST(AtlasAnalysis, FailedRunsAreCountedNotAveraged) {
  auto r = records();
  r[0].ok = false;
  r[0].metrics.clear();
  const auto a = analyse_atlas(mini(), r);
  EXPECT_EQ(a.failed, 1);
  const auto& pair = a.tasks[1].metrics[0].pairs[0];
  EXPECT_DOUBLE_EQ(pair.mean(0, 0), 1.0);
  EXPECT_EQ(pair.runs(0, 0), 1);
}

TEST(AtlasAnalysis, BadAtlasSectionNamesTheKey) {
  auto e = mini();
  e.document["atlas"] = {{"heat_map", {"success_rate"}}};
  try {
    atlas_heat_map_metrics(e);
    ADD_FAILURE();
  } catch (const InvalidInput& ex) {
    EXPECT_NE(std::string(ex.what()).find("atlas.heat_map: unknown key"), std::string::npos);
  }
  e.document["atlas"] = {{"heat_maps", {3}}};
  EXPECT_THROW(atlas_heat_map_metrics(e), InvalidInput);
}

TEST(AtlasAnalysis, FiguresAndDocument) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "ilosa_atlas_report_test";
  std::filesystem::remove_all(dir);
  const auto e = mini();
  const auto a = analyse_atlas(e, records());
  const auto figures = render_atlas_figures(a, dir.string());
  ASSERT_EQ(figures.size(), 4u);  // 2 tasks × 2 metrics
  int drawn = 0;
  for (const auto& f : figures) {
    if (f.file.empty()) continue;
    ++drawn;
    EXPECT_TRUE(std::filesystem::exists(dir / f.file)) << f.file;
  }
  EXPECT_EQ(drawn, 4);
  const std::string md = build_atlas_document(a, figures, e, 12.5, 2).markdown();
  for (const char* text :
       {"# Ablation atlas: mini", "6 of 12 planned runs found", "**Incomplete**", "## Task: unplug",
        "### Main effects on success_rate (unplug)", "| kernel | k1 | 0.75 ± 0.35 | 2 | 4 |",
        "| best 1 | k1 | variance-gradient | pseudo-inverse | 1.00 | 2 | 2 | 3.00 |",
        "Skipped by the config's rules (not run): 2 combinations, because k2 with kernel-scaled",
        "## Every combination and its run time"})
    EXPECT_NE(md.find(text), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ilosa::report
