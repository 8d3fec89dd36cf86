// A run's metrics from what the run recorded: loops are the task's loops (not turns about the
// motion's own centre), consistency only over wiped loops of successful roll-outs, the speeds
// of demonstration and evaluation estimated alike, rounds censored by the cap flagged.
#include "experiments/episode_metrics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ilosa::experiments {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// An evaluation roll-out at 100 Hz along p(t), pressing with 10 N throughout.
template <class Path>
void record(TimeseriesRecorder& series, int episode, double duration_s, Path path) {
  for (int i = 0; i * 0.01 <= duration_s + 1e-9; ++i) {
    TimeseriesRow row;
    row.phase = Phase::kEvaluation;
    row.episode = episode;
    row.time_s = i * 0.01;
    row.p_WE_m = path(row.time_s);
    row.contact_force_n = Eigen::Vector3d(0, 0, 10);
    series.add(row);
  }
}

tasks::DemonstrationRecording straight_demo(double speed_mps, double duration_s) {
  tasks::DemonstrationRecording d;
  const int n = static_cast<int>(duration_s / 0.1) + 1;
  d.time_s = Eigen::VectorXd::LinSpaced(n, 0.0, 0.1 * (n - 1));
  d.positions_m = Eigen::MatrixXd::Zero(n, 3);
  d.positions_m.col(0) = speed_mps * d.time_s;
  return d;
}

RunConfig periodic_config(int max_rounds) {
  RunConfig c;
  c.task = "wipe-board";
  c.interaction.max_correction_rounds = max_rounds;
  return c;
}

TEST(EpisodeMetrics, LoopsAreTheTasksLoopsNotTurnsAboutTheMotionsOwnCentre) {
  // A self-centred spiral, 20 turns of its own: the task (which counts passes about the board's
  // loop centre) found no loop in it.
  TimeseriesRecorder series;
  record(series, 0, 20.0, [](double t) {
    const double r = 0.005 + 0.0005 * t;
    return Eigen::Vector3d(0.48 + r * std::cos(kTwoPi * t), 0.01 + r * std::sin(kTwoPi * t), 0.2);
  });
  tasks::TaskProgress progress;
  progress.metrics = {{"loops_completed", 0.0},
                      {"loops_wiped", 0.0},
                      {"consistency_m", std::nan("")},
                      {"turns_about_centre", 0.0}};
  EpisodeMetrics metrics;
  metrics.add_demonstration(straight_demo(0.05, 4.0));
  metrics.add_rollout(Phase::kEvaluation, 0, progress, 20.0, false, false);
  const learners::IlosaLearner learner{learners::LearnerConfig{}};
  const auto m = metrics.finish(learner, series, periodic_config(2), true);
  EXPECT_EQ(m.at("loops_completed"), 0.0);
  EXPECT_TRUE(std::isnan(m.at("consistency_m")));  // absent: no wiped loops to compare
  EXPECT_EQ(m.at("consistency_loops"), 0.0);
}

TEST(EpisodeMetrics, ConsistencyOnlyOverSuccessfulRollOutsAndLoopsGoToTheirOwnTable) {
  TimeseriesRecorder series;
  const auto still = [](double) { return Eigen::Vector3d(0.45, 0.0, 0.2); };
  record(series, 0, 1.0, still);
  record(series, 1, 1.0, still);
  tasks::TaskProgress wiped, failed;
  wiped.success = true;
  wiped.metrics = {{"loops_completed", 5.0},
                   {"loops_wiped", 5.0},
                   {"consistency_m", 0.002},
                   {"loop_0_wiped", 1.0},
                   {"loop_1_wiped", 1.0}};
  failed.metrics = {{"loops_completed", 2.0},
                    {"loops_wiped", 2.0},
                    {"consistency_m", 0.05},
                    {"loop_0_wiped", 1.0}};
  EpisodeMetrics metrics;
  metrics.add_rollout(Phase::kEvaluation, 0, wiped, 1.0, false, false);
  metrics.add_rollout(Phase::kEvaluation, 1, failed, 1.0, false, false);
  const learners::IlosaLearner learner{learners::LearnerConfig{}};
  const auto m = metrics.finish(learner, series, periodic_config(2), true);
  EXPECT_DOUBLE_EQ(m.at("consistency_m"), 0.002);
  EXPECT_EQ(m.at("consistency_loops"), 5.0);
  EXPECT_EQ(m.count("loop_0_wiped"), 0u);  // per-loop numbers are not averaged into the run
  const CsvTable loops = metrics.loops_table();
  ASSERT_EQ(loops.rows(), 3);
  EXPECT_EQ(loops.header()[0], "rollout");
  EXPECT_EQ(loops.values()(2, 0), 1.0);  // the failed roll-out's loop 0
}

TEST(EpisodeMetrics, SpeedsOfDemonstrationAndEvaluationAreEstimatedAlike) {
  // Demonstrated at 5 cm/s for 4 s, then 1 s at rest; executed at 20 cm/s for 1 s, then at rest.
  tasks::DemonstrationRecording demo = straight_demo(0.05, 4.0);
  const Eigen::Index n = demo.time_s.size();
  demo.time_s.conservativeResize(n + 10);
  demo.positions_m.conservativeResize(n + 10, 3);
  for (Eigen::Index i = n; i < n + 10; ++i) {
    demo.time_s(i) = 0.1 * static_cast<double>(i);
    demo.positions_m.row(i) = demo.positions_m.row(n - 1);
  }
  TimeseriesRecorder series;
  record(series, 0, 3.0, [](double t) { return Eigen::Vector3d(0.2 * std::min(t, 1.0), 0, 0); });
  EpisodeMetrics metrics;
  metrics.add_demonstration(demo);
  metrics.add_rollout(Phase::kEvaluation, 0, tasks::TaskProgress{}, 3.0, false, false);
  const learners::IlosaLearner learner{learners::LearnerConfig{}};
  const auto m = metrics.finish(learner, series, RunConfig{}, false);
  EXPECT_NEAR(m.at("demo_peak_speed_mps"), 0.05, 1e-9);
  EXPECT_NEAR(m.at("demo_mean_speed_mps"), 0.05, 1e-9);  // the rest does not dilute it
  EXPECT_NEAR(m.at("eval_peak_speed_mps"), 0.2, 1e-6);
  EXPECT_NEAR(m.at("eval_mean_speed_mps"), 0.2, 0.01);
  EXPECT_NEAR(m.at("eval_demo_peak_speed_ratio"), 4.0, 1e-4);
}

TEST(EpisodeMetrics, RoundsThatEndAtTheCapAreFlaggedAsCensored) {
  const learners::IlosaLearner learner{learners::LearnerConfig{}};
  TimeseriesRecorder series;
  tasks::TaskProgress ok;
  ok.success = true;
  EpisodeMetrics capped, settled;
  capped.add_rollout(Phase::kInteraction, 0, ok, 10, false, true);
  capped.add_rollout(Phase::kInteraction, 1, ok, 10, false, true);  // still correcting at the cap
  settled.add_rollout(Phase::kInteraction, 0, ok, 10, false, true);
  settled.add_rollout(Phase::kInteraction, 1, ok, 10, false, false);  // quiet and successful
  EXPECT_EQ(capped.finish(learner, series, periodic_config(2), false).at("rounds_at_cap"), 1.0);
  EXPECT_EQ(settled.finish(learner, series, periodic_config(2), false).at("rounds_at_cap"), 0.0);
}

}  // namespace
}  // namespace ilosa::experiments
