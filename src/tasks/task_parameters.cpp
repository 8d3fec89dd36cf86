#include "tasks/task_parameters.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include "common/errors.hpp"

namespace ilosa::tasks {
namespace {

/// A bound as a person wrote it (0.1, not 0.10000000000000001).
std::string short_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

TaskParameters::TaskParameters(std::string task_name, std::vector<ParameterSpec> specs,
                               const ParameterMap& given)
    : task_name_(std::move(task_name)), specs_(std::move(specs)) {
  for (const ParameterSpec& spec : specs_) {
    ILOSA_DEMAND(!spec.key.empty() && spec.min_value <= spec.default_value &&
                 spec.default_value <= spec.max_value);
    ILOSA_DEMAND(values_.count(spec.key) == 0);
    values_[spec.key] = spec.default_value;
  }
  for (const auto& [key, value] : given) {
    const auto found = values_.find(key);
    if (found == values_.end()) {
      std::string known;
      for (const ParameterSpec& spec : specs_) known += (known.empty() ? "" : ", ") + spec.key;
      throw InvalidInput("task '" + task_name_ + "': unknown parameter '" + key +
                         "'; known: " + known);
    }
    found->second = value;
  }
  for (const ParameterSpec& spec : specs_) {
    const double value = values_.at(spec.key);
    require(std::isfinite(value) && value >= spec.min_value && value <= spec.max_value, "task '",
            task_name_, "': parameter ", spec.key, " must be in [", short_number(spec.min_value),
            ", ", short_number(spec.max_value), "], got ", value, " (", spec.description, ")");
    require(!spec.integer || value == std::round(value), "task '", task_name_, "': parameter ",
            spec.key, " must be a whole number, got ", value);
  }
}

double TaskParameters::get(const std::string& key) const {
  const auto found = values_.find(key);
  ILOSA_DEMAND(found != values_.end());
  return found->second;
}

int TaskParameters::get_int(const std::string& key) const {
  return static_cast<int>(std::lround(get(key)));
}

}  // namespace ilosa::tasks
