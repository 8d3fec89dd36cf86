#include "experiments/runs_table.hpp"

#include <cmath>
#include <cstdio>
#include <set>

namespace ilosa::experiments {
namespace {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

// Numbers to round trip (17 significant digits would be exact but unreadable; 12 keep every
// digit a metric here has and read back equal to what summary.json aggregates to 1e-12).
std::string number_cell(double value) {
  if (!std::isfinite(value)) return "";
  char text[64];
  std::snprintf(text, sizeof text, "%.12g", value);
  return text;
}

std::string json_cell(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return csv_cell(value.get<std::string>());
  if (value.is_number()) return number_cell(value.get<double>());
  return csv_cell(value.dump());
}

}  // namespace

std::string runs_csv(const std::vector<RunRecord>& records) {
  std::set<std::string> axes, metrics;
  for (const auto& r : records) {
    for (auto it = r.sweep_point.begin(); it != r.sweep_point.end(); ++it) axes.insert(it.key());
    for (const auto& [key, value] : r.metrics) metrics.insert(key);
  }
  std::string out = "id,group,variant";
  for (const auto& axis : axes) out += "," + csv_cell(axis);
  out += ",seed,status,wall_s,error";
  for (const auto& metric : metrics) out += "," + csv_cell(metric);
  out += "\n";
  for (const auto& r : records) {
    out += csv_cell(r.id) + "," + csv_cell(r.group) + "," + csv_cell(r.variant);
    for (const auto& axis : axes)
      out += "," + json_cell(r.sweep_point.value(axis, nlohmann::json()));
    out += "," + std::to_string(r.seed) + "," + (r.ok ? "ok" : "failed") + "," +
           number_cell(r.wall_s) + "," + csv_cell(r.error);
    for (const auto& metric : metrics) {
      const auto it = r.metrics.find(metric);
      out += "," + (it == r.metrics.end() ? std::string() : number_cell(it->second));
    }
    out += "\n";
  }
  return out;
}

}  // namespace ilosa::experiments
