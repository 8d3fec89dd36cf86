#include "hyperopt/registry.hpp"

#include <map>

#include "common/errors.hpp"
#include "hyperopt/ceres_lbfgs.hpp"
#include "hyperopt/nlopt_lbfgs.hpp"

namespace ilosa::hyperopt {
namespace {

using Factory = std::unique_ptr<Optimizer> (*)(const OptimizerOptions&);

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {kNloptLbfgsName, &make_nlopt_lbfgs},
      {kCeresLbfgsName, &make_ceres_lbfgs},
  };
  return table;
}

}  // namespace

std::unique_ptr<Optimizer> make_optimizer(const std::string& name,
                                          const OptimizerOptions& options) {
  const auto& table = factories();
  const auto found = table.find(name);
  if (found == table.end()) {
    std::string known;
    for (const auto& entry : table) known += (known.empty() ? "" : ", ") + entry.first;
    throw InvalidInput("unknown optimizer '" + name + "'; known: " + known);
  }
  return found->second(options);
}

std::vector<std::string> optimizer_names() {
  std::vector<std::string> names;
  for (const auto& entry : factories()) names.push_back(entry.first);
  return names;
}

}  // namespace ilosa::hyperopt
