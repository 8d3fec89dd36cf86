#include "experiments/skip_rules.hpp"

#include <algorithm>

#include "experiments/json_reader.hpp"

namespace ilosa::experiments {
namespace {

bool point_matches(const std::map<std::string, std::vector<nlohmann::json>>& condition,
                   const std::string& variant, const nlohmann::json& point) {
  for (const auto& [key, values] : condition) {
    const nlohmann::json actual =
        key == "variant" ? nlohmann::json(variant) : point.value(key, nlohmann::json());
    if (std::find(values.begin(), values.end(), actual) == values.end()) return false;
  }
  return true;
}

std::map<std::string, std::vector<nlohmann::json>> parse_condition(
    const nlohmann::json& section, const std::string& path,
    const std::map<std::string, std::vector<nlohmann::json>>& axes) {
  std::map<std::string, std::vector<nlohmann::json>> condition;
  if (section.is_null()) return condition;
  if (!section.is_object() || section.empty())
    fail_field(path, "must be a non-empty mapping of sweep axis (or variant) to value(s)", section);
  for (auto it = section.begin(); it != section.end(); ++it) {
    const std::string key_path = join_path(path, it.key());
    const auto axis = axes.find(it.key());
    if (axis == axes.end()) {
      std::string known;
      for (const auto& [name, levels] : axes) known += (known.empty() ? "" : ", ") + name;
      fail_field(key_path, "is not a sweep axis or 'variant'; known: " + known, it.key());
    }
    std::vector<nlohmann::json> values;
    if (it->is_array()) {
      if (it->empty()) fail_field(key_path, "must not be an empty list", *it);
      values.assign(it->begin(), it->end());
    } else {
      values.push_back(*it);
    }
    for (const auto& value : values) {
      if (std::find(axis->second.begin(), axis->second.end(), value) == axis->second.end())
        fail_field(key_path, "is not one of this axis's values", value);
    }
    condition[it.key()] = std::move(values);
  }
  return condition;
}

}  // namespace

bool SkipRule::matches(const std::string& variant, const nlohmann::json& point) const {
  if (!point_matches(when, variant, point)) return false;
  return unless.empty() || !point_matches(unless, variant, point);
}

std::vector<SkipRule> parse_skip_rules(
    const nlohmann::json& section, const std::map<std::string, std::vector<nlohmann::json>>& axes) {
  std::vector<SkipRule> rules;
  if (section.is_null()) return rules;
  if (!section.is_array()) fail_field("skip", "must be a list of rules", section);
  for (std::size_t i = 0; i < section.size(); ++i) {
    const std::string path = "skip[" + std::to_string(i) + "]";
    JsonReader r(section[i], path);
    SkipRule rule;
    rule.reason = r.string("reason", "");
    if (rule.reason.empty()) fail_field(r.field_path("reason"), "is required (say why)", nullptr);
    rule.when = parse_condition(r.raw("when"), r.field_path("when"), axes);
    if (rule.when.empty()) fail_field(r.field_path("when"), "is required", nullptr);
    rule.unless = parse_condition(r.raw("unless"), r.field_path("unless"), axes);
    r.finish();
    rules.push_back(std::move(rule));
  }
  return rules;
}

const SkipRule* skipping_rule(const std::vector<SkipRule>& rules, const std::string& variant,
                              const nlohmann::json& point) {
  for (const auto& rule : rules)
    if (rule.matches(variant, point)) return &rule;
  return nullptr;
}

}  // namespace ilosa::experiments
