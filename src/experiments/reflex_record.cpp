#include "experiments/reflex_record.hpp"

#include <limits>

namespace ilosa::experiments {

nlohmann::json reflexes_to_json(const std::vector<ReflexEvent>& events) {
  nlohmann::json list = nlohmann::json::array();
  for (const ReflexEvent& e : events) {
    const char* phase = e.demonstration                 ? "demonstration"
                        : e.phase == Phase::kEvaluation ? "evaluation"
                                                        : "interaction";
    list.push_back({{"phase", phase},
                    {"episode", e.episode},
                    {"reflex", e.reflex.limit},
                    {"joint", e.reflex.joint},
                    {"reflex_at_s", e.reflex.at_s},
                    {"reflex_limit", e.reflex.limit_value},
                    {"reflex_value", e.reflex.value}});
  }
  return list;
}

void add_reflex_metrics(const std::vector<ReflexEvent>& events,
                        std::map<std::string, double>& metrics) {
  int evaluation = 0;
  int demonstration = 0;
  for (const ReflexEvent& e : events) {
    if (e.demonstration) ++demonstration;
    if (e.demonstration || e.phase != Phase::kEvaluation) continue;
    if (evaluation++ == 0) {
      metrics["reflex_at_s"] = e.reflex.at_s;
      metrics["reflex_limit"] = e.reflex.limit_value;
      metrics["reflex_value"] = e.reflex.value;
    }
  }
  metrics["reflex"] = evaluation;
  metrics["demonstration_reflexes"] = demonstration;
}

void add_motion_peak_metrics(const control::MotionPeaks& evaluation,
                             const control::MotionPeaks& interaction,
                             std::map<std::string, double>& metrics) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool eval = evaluation.ticks > 0;
  metrics["peak_joint_acceleration_ratio"] = eval ? evaluation.joint_acceleration_ratio : nan;
  metrics["peak_joint_acceleration_joint"] = eval ? evaluation.joint : nan;
  metrics["peak_joint_acceleration_radps2"] = eval ? evaluation.joint_acceleration_rad_per_s2 : nan;
  metrics["peak_tcp_acceleration_mps2"] = eval ? evaluation.tcp_acceleration_m_per_s2 : nan;
  metrics["peak_tcp_angular_acceleration_radps2"] =
      eval ? evaluation.tcp_angular_acceleration_rad_per_s2 : nan;
  const bool teach = interaction.ticks > 0;
  metrics["interaction_peak_joint_acceleration_ratio"] =
      teach ? interaction.joint_acceleration_ratio : nan;
  metrics["interaction_peak_tcp_acceleration_mps2"] =
      teach ? interaction.tcp_acceleration_m_per_s2 : nan;
}

std::map<std::string, int> count_evaluation_reflexes(const nlohmann::json& reflexes) {
  std::map<std::string, int> counts;
  if (!reflexes.is_array()) return counts;
  for (const auto& e : reflexes)
    if (e.value("phase", "") == "evaluation") ++counts[e.value("reflex", "unknown")];
  return counts;
}

}  // namespace ilosa::experiments
