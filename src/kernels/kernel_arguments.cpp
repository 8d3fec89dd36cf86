#include "kernels/kernel_arguments.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::kernels {

void KernelArguments::add_flag(const std::string& flag, std::size_t position) {
  require(flags_.count(flag) == 0, "kernel spec: flag '", flag, "' given twice to '", kernel_name_,
          "' at position ", position);
  flags_[flag] = position;
}

void KernelArguments::add_value(const std::string& key, std::vector<double> values,
                                std::size_t position) {
  require(values_.count(key) == 0, "kernel spec: '", key, "' given twice to '", kernel_name_,
          "' at position ", position);
  values_[key] = Value{std::move(values), position};
}

bool KernelArguments::take_flag(const std::string& flag) { return flags_.erase(flag) > 0; }

std::vector<double> KernelArguments::take_values(const std::string& key,
                                                 std::vector<double> fallback) {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  auto values = std::move(it->second.values);
  values_.erase(it);
  return values;
}

double KernelArguments::take_value(const std::string& key, double fallback) {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  require(it->second.values.size() == 1, "kernel spec: '", kernel_name_, "' takes one number for '",
          key, "' (position ", it->second.position, "), got ", it->second.values.size());
  const double value = it->second.values[0];
  values_.erase(it);
  return value;
}

std::pair<double, double> KernelArguments::take_bounds(const std::string& key,
                                                       std::pair<double, double> fallback) {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const auto& v = it->second.values;
  require(v.size() == 2, "kernel spec: '", key, "' of '", kernel_name_,
          "' must be [lower,upper] (position ", it->second.position, "), got ", v.size(),
          " numbers");
  require(v[0] > 0 && v[1] > v[0] && std::isfinite(v[1]), "kernel spec: '", key, "' of '",
          kernel_name_, "' must satisfy 0 < lower < upper < inf (position ", it->second.position,
          "), got [", v[0], ",", v[1], "]");
  const std::pair<double, double> bounds{v[0], v[1]};
  values_.erase(it);
  return bounds;
}

void KernelArguments::require_all_taken() const {
  for (const auto& [flag, position] : flags_) {
    throw InvalidInput(detail::concat("kernel spec: '", kernel_name_, "' has no option '", flag,
                                      "' (position ", position, ")"));
  }
  for (const auto& [key, value] : values_) {
    throw InvalidInput(detail::concat("kernel spec: '", kernel_name_, "' has no parameter '", key,
                                      "' (position ", value.position, ")"));
  }
}

}  // namespace ilosa::kernels
