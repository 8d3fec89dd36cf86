#pragma once
// Combinations of a sweep that cannot run together, skipped by rules written in the config
// instead of failing at run time (the compact regressor needs a compactly supported kernel):
//
//   skip:
//     - reason: the compact regressor needs a compactly supported kernel
//       when: {learner.regressor: compact}      # every key matches (a value or a list of them)
//       unless: {kernel: wendland}              # … and not every key of this one
//
// Keys are sweep axes (a dotted path, or the name of an axis of named levels) or `variant`;
// values are compared with the point's value (a level's name for named levels).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ilosa::experiments {

struct SkipRule {
  std::string reason;
  /// Axis (or `variant`) → the values any of which matches.
  std::map<std::string, std::vector<nlohmann::json>> when;
  std::map<std::string, std::vector<nlohmann::json>> unless;

  /// True if the run of `variant` at `point` (axis → value) is skipped by this rule.
  bool matches(const std::string& variant, const nlohmann::json& point) const;
};

/// Parses the `skip` list. `axes` maps every axis name to its allowed values (levels), with
/// `variant` among them; a key or value outside them is an error naming its path and the value,
/// so a typo cannot silently skip nothing.
std::vector<SkipRule> parse_skip_rules(
    const nlohmann::json& section, const std::map<std::string, std::vector<nlohmann::json>>& axes);

/// The first rule that skips the run of `variant` at `point`, or null.
const SkipRule* skipping_rule(const std::vector<SkipRule>& rules, const std::string& variant,
                              const nlohmann::json& point);

}  // namespace ilosa::experiments
