#pragma once
// The reflexes of a run's roll-outs (control/reflexes.hpp) as the run's record keeps them:
// metrics.json's `reflexes` list (one entry per roll-out that a reflex ended: phase, episode,
// `reflex` the limit's name, `joint`, `reflex_at_s` since the roll-out's start, `reflex_limit`,
// `reflex_value`) and four numbers among its metrics: `reflex` (evaluation roll-outs ended by
// a reflex) and `reflex_at_s`, `reflex_limit`, `reflex_value` of the first of them (absent
// without one). summary.json counts them per variant (`reflexes`, `reflex_limits`).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/motion_peaks.hpp"
#include "control/reflexes.hpp"
#include "experiments/timeseries.hpp"

namespace ilosa::experiments {

struct ReflexEvent {
  Phase phase = Phase::kEvaluation;
  int episode = 0;
  control::Reflex reflex;  ///< at_s counted from the roll-out's start
  /// A reflex during a kinesthetic demonstration (`episode` is the demonstration's index; the
  /// recording ends there, as the person's would when the arm stops): `phase` is then unused.
  bool demonstration = false;
};

/// The `reflexes` list of metrics.json.
nlohmann::json reflexes_to_json(const std::vector<ReflexEvent>& events);

/// Adds `reflex`, `reflex_at_s`, `reflex_limit`, `reflex_value` (of the evaluation) and
/// `demonstration_reflexes` to a run's metrics.
void add_reflex_metrics(const std::vector<ReflexEvent>& events,
                        std::map<std::string, double>& metrics);

/// Adds the arm's peak accelerations against the Panda's acceleration limits, which are not
/// reflexes under torque control (control/motion_peaks.hpp), over the evaluation roll-outs:
/// `peak_joint_acceleration_ratio` (max |q̈_i| / q̈_max,i), `peak_joint_acceleration_joint`
/// (1..7), `peak_joint_acceleration_radps2` (signed), `peak_tcp_acceleration_mps2` (against
/// 13 m/s²), `peak_tcp_angular_acceleration_radps2` (against 25 rad/s²); and over the
/// interaction rounds `interaction_peak_joint_acceleration_ratio`,
/// `interaction_peak_tcp_acceleration_mps2`. NaN where the phase had no roll-out.
void add_motion_peak_metrics(const control::MotionPeaks& evaluation,
                             const control::MotionPeaks& interaction,
                             std::map<std::string, double>& metrics);

/// Evaluation reflexes of a `reflexes` list per limit name (for summary.json).
std::map<std::string, int> count_evaluation_reflexes(const nlohmann::json& reflexes);

}  // namespace ilosa::experiments
