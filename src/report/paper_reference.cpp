#include "report/paper_reference.hpp"

#include <cstdio>
#include <map>

namespace ilosa::report {
namespace {

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

const experiments::Summary* find_summary(
    const std::vector<std::pair<std::string, experiments::Summary>>& summaries,
    const std::string& key) {
  for (const auto& [k, s] : summaries) {
    if (k == key) return &s;
  }
  return nullptr;
}

// The mean of `metric` in `group` of `summary`, if the run measured it.
std::optional<double> mean_of(const experiments::Summary* summary, const std::string& group,
                              const std::string& metric) {
  if (summary == nullptr) return std::nullopt;
  const auto g = summary->groups.find(group);
  if (g == summary->groups.end()) return std::nullopt;
  const auto m = g->second.metrics.find(metric);
  if (m == g->second.metrics.end() || m->second.n == 0) return std::nullopt;
  return m->second.mean;
}

FindingCheck ratio_check(const experiments::Summary* s, const std::string& experiment,
                         const std::string& claim, const std::string& metric,
                         const std::string& numerator, const std::string& denominator, double bound,
                         bool at_least, const char* unit, double scale) {
  FindingCheck check{experiment, claim, "not measured in this run", std::nullopt};
  const auto a = mean_of(s, numerator, metric), b = mean_of(s, denominator, metric);
  if (!a || !b) return check;
  check.measured = numerator + " " + format("%.3g", *a * scale) + " " + unit + ", " + denominator +
                   " " + format("%.3g", *b * scale) + " " + unit;
  if (!(*b > 0)) {  // no ratio: e.g. the attractor-only runs never reached the contact loss
    check.measured += ": no ratio (the second is 0)";
    return check;
  }
  const double ratio = *a / *b;
  check.measured += ": ratio " + format("%.3g", ratio);
  check.holds = at_least ? ratio >= bound : ratio <= bound;
  return check;
}

}  // namespace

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
  };
  const auto it = known.find(metric);
  if (it != known.end()) return it->second;
  return {metric, 1};
}

const std::vector<std::string>& table_metrics(const std::string& experiment) {
  static const std::map<std::string, std::vector<std::string>> tables = {
      {"A", {"success_rate", "demo_time_s", "feedback_time_s", "data_efficiency", "goal_error_m"}},
      {"A2", {"success_rate", "goal_error_m", "diverged_rollouts"}},
      {"B",
       {"success_rate", "feedback_time_s", "data_efficiency", "goal_error_m",
        "peak_speed_after_contact_loss_mps"}},
      {"C", {"success_rate", "loops_completed", "loops_wiped", "consistency_m", "data_efficiency"}},
      {"D",
       {"success_rate", "total_teaching_time_s", "correction_rounds", "data_efficiency",
        "feedback_time_s"}},
      {"C-ls", {"success_rate", "loops_completed", "loops_wiped", "consistency_m"}},
      {"D-ls", {"success_rate", "goal_error_m", "correction_rounds", "data_efficiency"}},
  };
  static const std::vector<std::string> none;
  const auto it = tables.find(experiment);
  return it == tables.end() ? none : it->second;
}

std::vector<FindingCheck> check_findings(
    const std::vector<std::pair<std::string, experiments::Summary>>& summaries) {
  std::vector<FindingCheck> out;
  out.push_back(ratio_check(find_summary(summaries, "A2"), "A2",
                            "the stabilising prior reduces the mean goal error under disturbance "
                            "at least 5× (paper: 33.7 cm → 3.3 cm)",
                            "goal_error_m", "prior-off", "prior-on", 5.0, true, "cm", 100));
  out.push_back(ratio_check(find_summary(summaries, "B"), "B",
                            "after contact loss, the peak TCP speed with variable stiffness and "
                            "bounded attractor is ≤ 0.6× that of attractor-only (paper: < 0.5×)",
                            "peak_speed_after_contact_loss_mps", "variable-stiffness-contact-loss",
                            "attractor-only-contact-loss", 0.6, false, "m/s", 1));
  {
    const auto* c = find_summary(summaries, "C");
    FindingCheck check{"C", "at least 5 wiped loops with consistency ≤ 1 cm (paper: 0.3 cm)",
                       "not measured in this run", std::nullopt};
    const auto loops = mean_of(c, "free", "loops_wiped");
    const auto consistency = mean_of(c, "free", "consistency_m");
    if (loops && consistency) {
      check.measured = format("%.3g loops wiped, consistency %.3g cm", *loops, *consistency * 100);
      check.holds = *loops >= 5 && *consistency <= 0.01;
    } else if (loops) {  // consistency needs two loops
      check.measured =
          format("%.3g loops wiped; consistency not measured (fewer than two loops)", *loops);
      check.holds = false;
    }
    out.push_back(check);
  }
  for (const char* key : {"A", "D"}) {
    const auto* s = find_summary(summaries, key);
    FindingCheck check{key,
                       "success in every run, with data efficiency ≥ 90 % under the paper's "
                       "update rule",
                       "not measured in this run", std::nullopt};
    if (s != nullptr && !s->groups.empty()) {
      bool holds = true;
      std::string measured;
      for (const auto& [group, g] : s->groups) {
        const auto success = mean_of(s, group, "success_rate");
        const auto efficiency = mean_of(s, group, "data_efficiency");
        if (!success || !efficiency) {
          holds = false;
          measured += group + ": not measured; ";
          continue;
        }
        measured += group + format(": success %.0f %%, data efficiency %.1f %%; ", *success * 100,
                                   *efficiency * 100);
        holds = holds && *success == 1.0 && *efficiency >= 0.9 && g.failed == 0;
      }
      check.measured = measured.substr(0, measured.size() - 2);
      check.holds = holds;
    }
    out.push_back(check);
  }
  return out;
}

}  // namespace ilosa::report
