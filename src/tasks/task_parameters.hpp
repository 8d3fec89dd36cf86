#pragma once
// A task's parameters: named numbers with defaults, units and ranges, as an experiment config
// gives them (`task: {name: unplug, parameters: {release_force_n: 40}}`). Every task declares
// its specs once; an unknown key or a value out of range throws ilosa::InvalidInput naming the
// task, the key and the value.
#include <map>
#include <string>
#include <vector>

namespace ilosa::tasks {

/// name → value, as given by a config (missing keys take their defaults).
using ParameterMap = std::map<std::string, double>;

struct ParameterSpec {
  std::string key;  ///< with its unit as a suffix: release_force_n, box_mass_kg
  double default_value = 0.0;
  double min_value = 0.0;  ///< inclusive bounds
  double max_value = 0.0;
  std::string description;  ///< one line, for docs and error messages
  bool integer = false;     ///< the value must be a whole number (counts, seeds)
};

class TaskParameters {
 public:
  /// Validates the specs (ILOSA_DEMAND: a spec is code, not input) and the given values.
  TaskParameters(std::string task_name, std::vector<ParameterSpec> specs,
                 const ParameterMap& given);

  /// The value of a declared key (aborts for an undeclared one: a programming error).
  double get(const std::string& key) const;
  /// get() of an integer spec, as an int.
  int get_int(const std::string& key) const;
  /// All values, defaults filled in (for metrics.json).
  const ParameterMap& values() const { return values_; }
  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const std::string& task_name() const { return task_name_; }

 private:
  std::string task_name_;
  std::vector<ParameterSpec> specs_;
  ParameterMap values_;
};

}  // namespace ilosa::tasks
