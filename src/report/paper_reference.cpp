#include "report/paper_reference.hpp"

#include <map>

namespace ilosa::report {

const std::vector<PaperValue>& paper_values() {
  static const std::vector<PaperValue> values = {
      // Table I: unplugging, 1 vs 3 demonstrations.
      {"A", "one-demo", "demo_time_s", 6.7},
      {"A", "one-demo", "feedback_time_s", 1.96},
      {"A", "one-demo", "data_efficiency", 0.954},
      {"A", "one-demo", "goal_error_m", 0.009},
      {"A", "three-demos", "demo_time_s", 23.8},
      {"A", "three-demos", "feedback_time_s", 1.61},
      {"A", "three-demos", "data_efficiency", 0.961},
      {"A", "three-demos", "goal_error_m", 0.014},
      // Table II: random pushes N(10, 5) N every 0.2 s (3 of 5 runs diverged without prior).
      {"A2", "prior-off", "goal_error_m", 0.337},
      {"A2", "prior-on", "goal_error_m", 0.033},
      // Table III: pushing a box.
      {"B", "variable-stiffness", "feedback_time_s", 4.2},
      {"B", "variable-stiffness", "data_efficiency", 0.958},
      {"B", "variable-stiffness", "goal_error_m", 0.008},
      // Table IV: wiping (83.1 % data efficiency while adapting to the obstacle).
      {"C", "free", "consistency_m", 0.003},
      {"C", "free", "data_efficiency", 0.985},
      {"C", "obstacle", "data_efficiency", 0.831},
      // Table V: inserting a plug, 15 users.
      {"D", "", "total_teaching_time_s", 95.8},
      {"D", "", "correction_rounds", 2.07},
      {"D", "", "data_efficiency", 1.0},
  };
  return values;
}

std::optional<double> paper_value(const std::string& experiment, const std::string& group,
                                  const std::string& metric) {
  for (const PaperValue& v : paper_values()) {
    if (v.experiment == experiment && (v.group.empty() || v.group == group) && v.metric == metric)
      return v.value;
  }
  return std::nullopt;
}

MetricDisplay metric_display(const std::string& metric) {
  static const std::map<std::string, MetricDisplay> known = {
      {"success_rate", {"success [%]", 100}},
      {"goal_error_m", {"goal error [cm]", 100}},
      {"data_efficiency", {"data efficiency [%]", 100}},
      {"feedback_time_s", {"feedback time [s]", 1}},
      {"demo_time_s", {"demonstration time [s]", 1}},
      {"total_teaching_time_s", {"total teaching time [s]", 1}},
      {"correction_rounds", {"correction rounds", 1}},
      {"consistency_m", {"consistency (max RMSE between loops) [cm]", 100}},
      {"peak_speed_after_contact_loss_mps", {"peak speed after contact loss [m/s]", 1}},
      {"loops_completed", {"loops completed", 1}},
      {"loops_wiped", {"loops wiped (every cell)", 1}},
      {"diverged_rollouts", {"diverged roll-outs", 1}},
      {"correction_data_efficiency", {"data efficiency without goal presses [%]", 100}},
      {"goal_labels", {"goal presses", 1}},
      {"rounds_at_cap", {"runs whose teaching the round cap ended", 1}},
      {"push_progress_at_contact_loss", {"push progress at contact loss [%]", 100}},
      {"speed_at_contact_loss_mps", {"TCP speed at contact loss [m/s]", 1}},
      {"box_speed_at_contact_loss_mps", {"box speed at contact loss [m/s]", 1}},
      {"peak_pull_force_n", {"peak pull force over the release [N]", 1}},
      {"mean_normal_force_n", {"mean normal force over time [N]", 1}},
      {"obstacle_hit", {"runs hitting the obstacle [%]", 100}},
  };
  const auto it = known.find(metric);
  if (it != known.end()) return it->second;
  return {metric, 1};
}

const std::vector<std::string>& table_metrics(const std::string& experiment) {
  static const std::map<std::string, std::vector<std::string>> tables = {
      {"A",
       {"success_rate", "demo_time_s", "feedback_time_s", "data_efficiency",
        "correction_data_efficiency", "goal_labels", "goal_error_m", "peak_pull_force_n"}},
      {"A2", {"success_rate", "goal_error_m", "diverged_rollouts"}},
      {"B",
       {"success_rate", "feedback_time_s", "data_efficiency", "goal_error_m",
        "push_progress_at_contact_loss", "box_speed_at_contact_loss_mps",
        "peak_speed_after_contact_loss_mps", "rounds_at_cap"}},
      {"C",
       {"success_rate", "loops_completed", "loops_wiped", "consistency_m", "data_efficiency",
        "obstacle_hit"}},
      {"D",
       {"success_rate", "total_teaching_time_s", "correction_rounds", "rounds_at_cap",
        "data_efficiency", "feedback_time_s", "goal_error_m"}},
      {"C-ls", {"success_rate", "loops_completed", "loops_wiped", "consistency_m"}},
      {"D-ls", {"success_rate", "goal_error_m", "correction_rounds", "data_efficiency"}},
  };
  static const std::vector<std::string> none;
  const auto it = tables.find(experiment);
  return it == tables.end() ? none : it->second;
}

}  // namespace ilosa::report
