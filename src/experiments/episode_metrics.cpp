#include "experiments/episode_metrics.hpp"

#include <cmath>
#include <limits>
#include <set>

namespace ilosa::experiments {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio_or_nan(double a, double b) { return b > 0 && std::isfinite(a) ? a / b : kNaN; }
}  // namespace

bool per_loop_metric(const std::string& key, int& loop, std::string& field) {
  if (key.rfind("loop_", 0) != 0) return false;
  const auto end = key.find('_', 5);
  if (end == std::string::npos || end == 5) return false;
  const std::string digits = key.substr(5, end - 5);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return false;
  loop = std::stoi(digits);
  field = key.substr(end + 1);
  return !field.empty();
}

void EpisodeMetrics::add_demonstration(const tasks::DemonstrationRecording& recording) {
  demo_time_s_ += recording.duration_s();
  if (recording.time_s.size() > 1) demo_speed_.add(recording.time_s, recording.positions_m);
}

void EpisodeMetrics::add_rollout(Phase phase, int episode, const tasks::TaskProgress& progress,
                                 double duration_s, bool diverged, bool corrected) {
  rollouts_.push_back({phase, episode, progress, duration_s, diverged, corrected});
}

std::map<std::string, double> EpisodeMetrics::finish(const learners::IlosaLearner& learner,
                                                     const TimeseriesRecorder& series,
                                                     const RunConfig& config, bool periodic) const {
  std::map<std::string, double> m;
  const auto& c = learner.counters();
  m["demo_time_s"] = demo_time_s_;
  m["training_s"] = training_s_;
  m["feedback_steps"] = static_cast<double>(c.feedback_steps);
  m["modifications"] = static_cast<double>(c.modifications);
  m["additions"] = static_cast<double>(c.additions);
  m["goal_labels"] = static_cast<double>(c.goal_labels);
  m["feedback_time_s"] = c.feedback_time_s(config.learner.control_rate_hz);
  // Without feedback the ratio is 0/0: absent, not the learner's vacuous 1.
  m["data_efficiency"] = c.feedback_steps > 0 ? c.data_efficiency() : kNaN;
  m["goal_modifications"] = static_cast<double>(c.goal_modifications);
  m["correction_data_efficiency"] =
      c.feedback_steps > c.goal_labels ? c.correction_data_efficiency() : kNaN;
  m["database_size"] = static_cast<double>(learner.size());

  double interaction_s = 0;
  int rounds = 0, correction_rounds = 0;
  bool last_round_corrected_or_failed = false;
  std::vector<const Rollout*> evaluation;
  for (const auto& r : rollouts_) {
    if (r.phase == Phase::kInteraction) {
      interaction_s += r.duration_s;
      ++rounds;
      if (r.corrected) ++correction_rounds;
      last_round_corrected_or_failed = r.corrected || !r.progress.success;
    } else {
      evaluation.push_back(&r);
    }
  }
  m["interaction_rounds"] = rounds;
  m["correction_rounds"] = correction_rounds;
  // The teaching stopped because the cap was reached, not because a round went without
  // correction and succeeded: the rounds and the teaching time are censored at the cap.
  m["rounds_at_cap"] =
      rounds >= config.interaction.max_correction_rounds && last_round_corrected_or_failed ? 1 : 0;
  m["interaction_time_s"] = interaction_s;
  m["total_teaching_time_s"] = demo_time_s_ + interaction_s;

  double successes = 0, goal_error = 0, diverged = 0;
  std::map<std::string, std::vector<double>> task_metrics;
  std::vector<double> consistency;
  double consistency_loops = 0;
  SpeedSummary eval_speed;
  for (const Rollout* r : evaluation) {
    const bool success = r->progress.success && !r->diverged;
    successes += success ? 1 : 0;
    goal_error += r->progress.goal_error_m;
    diverged += r->diverged ? 1 : 0;
    int loop = 0;
    std::string field;
    for (const auto& [key, value] : r->progress.metrics)
      if (!per_loop_metric(key, loop, field)) task_metrics[key].push_back(value);
    if (periodic && success) {
      const auto it = r->progress.metrics.find("consistency_m");
      const auto wiped = r->progress.metrics.find("loops_wiped");
      if (it != r->progress.metrics.end() && std::isfinite(it->second)) {
        consistency.push_back(it->second);
        consistency_loops += wiped != r->progress.metrics.end() ? wiped->second : 0;
      }
    }
    const auto [first, last] = series.range(Phase::kEvaluation, r->episode);
    if (last - first > 1)
      eval_speed.add(series.column("t", first, last), series.columns({"x", "y", "z"}, first, last));
  }
  const double n = static_cast<double>(evaluation.size());
  m["success_rate"] = n > 0 ? successes / n : kNaN;
  m["goal_error_m"] = n > 0 ? goal_error / n : kNaN;
  m["diverged_rollouts"] = diverged;
  for (const auto& [key, values] : task_metrics)
    if (!m.count(key)) m[key] = mean_and_std(values).mean;
  if (periodic) {
    // Over the wiped loops of successful roll-outs only: loops that did not do the task, or
    // roll-outs that wiped nothing, have no consistency to contribute.
    m["consistency_m"] = consistency.empty() ? kNaN : mean_and_std(consistency).mean;
    m["consistency_loops"] = consistency_loops;
  }
  m["demo_peak_speed_mps"] = demo_speed_.peak_mps();
  m["demo_mean_speed_mps"] = demo_speed_.mean_mps();
  m["eval_peak_speed_mps"] = eval_speed.peak_mps();
  m["eval_mean_speed_mps"] = eval_speed.mean_mps();
  m["eval_demo_peak_speed_ratio"] = ratio_or_nan(eval_speed.peak_mps(), demo_speed_.peak_mps());
  m["eval_demo_mean_speed_ratio"] = ratio_or_nan(eval_speed.mean_mps(), demo_speed_.mean_mps());
  return m;
}

CsvTable EpisodeMetrics::loops_table() const {
  std::set<std::string> fields;
  std::vector<std::map<std::string, double>> rows;
  for (const auto& r : rollouts_) {
    if (r.phase != Phase::kEvaluation) continue;
    std::map<int, std::map<std::string, double>> loops;
    int loop = 0;
    std::string field;
    for (const auto& [key, value] : r.progress.metrics)
      if (per_loop_metric(key, loop, field)) {
        loops[loop][field] = value;
        fields.insert(field);
      }
    for (auto& [k, values] : loops) {
      values["rollout"] = r.episode;
      values["loop"] = k;
      rows.push_back(values);
    }
  }
  std::vector<std::string> header = {"rollout", "loop"};
  header.insert(header.end(), fields.begin(), fields.end());
  Eigen::MatrixXd values(static_cast<Eigen::Index>(rows.size()),
                         static_cast<Eigen::Index>(header.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < header.size(); ++j) {
      const auto it = rows[i].find(header[j]);
      values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          it != rows[i].end() ? it->second : kNaN;
    }
  return CsvTable(header, values);
}

}  // namespace ilosa::experiments
