#include "experiments/episode_metrics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "experiments/metrics.hpp"

namespace ilosa::experiments {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

void EpisodeMetrics::add_rollout(Phase phase, int episode, const tasks::TaskProgress& progress,
                                 double duration_s, bool diverged, bool feedback) {
  rollouts_.push_back({phase, episode, progress, duration_s, diverged, feedback});
}

std::pair<double, int> loop_consistency(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                        const Eigen::Ref<const Eigen::MatrixXd>& contact_forces,
                                        double contact_n) {
  Eigen::Index first = 0;
  while (first < positions.rows() && contact_forces.row(first).norm() < contact_n) ++first;
  if (positions.rows() - first < 3) return {kNaN, 0};
  const Eigen::MatrixXd p = positions.bottomRows(positions.rows() - first);
  const Eigen::MatrixXd centred = p.rowwise() - p.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred.transpose() * centred);
  // Eigenvalues ascend: the last two eigenvectors span the plane of the loops.
  const Eigen::MatrixXd planar = centred * eig.eigenvectors().rightCols(2);
  const auto bounds = loop_boundaries(planar, 0, 1);
  std::vector<Eigen::MatrixXd> loops;
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k)
    loops.emplace_back(p.middleRows(bounds[k], bounds[k + 1] - bounds[k] + 1));
  if (loops.size() < 2) return {kNaN, static_cast<int>(loops.size())};
  return {consistency_m(loops), static_cast<int>(loops.size())};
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
  m["database_size"] = static_cast<double>(learner.size());

  double interaction_s = 0;
  int rounds = 0, correction_rounds = 0;
  std::vector<const Rollout*> evaluation;
  for (const auto& r : rollouts_) {
    if (r.phase == Phase::kInteraction) {
      interaction_s += r.duration_s;
      ++rounds;
      if (r.feedback) ++correction_rounds;
    } else {
      evaluation.push_back(&r);
    }
  }
  m["interaction_rounds"] = rounds;
  m["correction_rounds"] = correction_rounds;
  m["interaction_time_s"] = interaction_s;
  m["total_teaching_time_s"] = demo_time_s_ + interaction_s;

  double successes = 0, goal_error = 0, diverged = 0;
  std::map<std::string, std::vector<double>> task_metrics;
  for (const Rollout* r : evaluation) {
    successes += r->progress.success && !r->diverged ? 1 : 0;
    goal_error += r->progress.goal_error_m;
    diverged += r->diverged ? 1 : 0;
    for (const auto& [key, value] : r->progress.metrics) task_metrics[key].push_back(value);
  }
  const double n = static_cast<double>(evaluation.size());
  m["success_rate"] = n > 0 ? successes / n : kNaN;
  m["goal_error_m"] = n > 0 ? goal_error / n : kNaN;
  m["diverged_rollouts"] = diverged;
  for (const auto& [key, values] : task_metrics)
    if (!m.count(key)) m[key] = mean_and_std(values).mean;

  if (periodic) {
    std::vector<double> consistency, loops;
    for (const Rollout* r : evaluation) {
      const auto [first, last] = series.range(Phase::kEvaluation, r->episode);
      if (last - first < 3) continue;
      const auto [cons, count] = loop_consistency(series.columns({"x", "y", "z"}, first, last),
                                                  series.columns({"fx", "fy", "fz"}, first, last));
      consistency.push_back(cons);
      loops.push_back(count);
    }
    m["consistency_m"] = consistency.empty() ? kNaN : mean_and_std(consistency).mean;
    m["loops_completed"] = loops.empty() ? 0 : mean_and_std(loops).mean;
  }
  return m;
}

}  // namespace ilosa::experiments
