#pragma once
// The arguments of one kernel in a spec string, e.g. `rbf(ard, length_scale=[0.1,0.2],
// bounds=[0.01,1])`, as handed to that kernel's factory. Factories take what they understand;
// whatever is left is an error that names the argument and its position in the spec.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace ilosa::kernels {

class KernelArguments {
 public:
  KernelArguments(std::string kernel_name, std::size_t position)
      : kernel_name_(std::move(kernel_name)), position_(position) {}

  void add_flag(const std::string& flag, std::size_t position);
  void add_value(const std::string& key, std::vector<double> values, std::size_t position);

  /// True (and consumed) if the bare flag was given.
  bool take_flag(const std::string& flag);
  /// The values of `key` (consumed), or `fallback` if absent.
  std::vector<double> take_values(const std::string& key, std::vector<double> fallback);
  /// A single value; a list is an error.
  double take_value(const std::string& key, double fallback);
  /// A [lower, upper] pair with 0 < lower < upper.
  std::pair<double, double> take_bounds(const std::string& key, std::pair<double, double> fallback);
  /// Throws InvalidInput for any argument no factory took.
  void require_all_taken() const;

  const std::string& kernel_name() const { return kernel_name_; }
  std::size_t position() const { return position_; }

 private:
  struct Value {
    std::vector<double> values;
    std::size_t position;
  };
  std::string kernel_name_;
  std::size_t position_;
  std::map<std::string, std::size_t> flags_;
  std::map<std::string, Value> values_;
};

}  // namespace ilosa::kernels
