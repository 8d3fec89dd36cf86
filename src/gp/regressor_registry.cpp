#include "gp/regressor_registry.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "common/errors.hpp"
#include "gp/sparse_fitc.hpp"

namespace ilosa::gp {
namespace {

using Factory = std::function<std::unique_ptr<Regressor>(const RegressorOptions&)>;

const std::map<std::string, Factory>& table() {
  static const std::map<std::string, Factory> regressors = {
      {"compact", [](const RegressorOptions& o) { return std::make_unique<CompactGp>(o.compact); }},
      {"exact", [](const RegressorOptions& o) { return std::make_unique<ExactGp>(o.exact); }},
      {"sparse-fitc",
       [](const RegressorOptions& o) { return std::make_unique<SparseFitc>(o.sparse); }},
      {"sparse-vfe",
       [](const RegressorOptions& o) { return std::make_unique<SparseVfe>(o.sparse); }},
  };
  return regressors;
}

}  // namespace

void RegressorOptions::validate() const {
  exact.validate();
  sparse.validate();
  compact.validate();
}

std::unique_ptr<Regressor> make_regressor(const std::string& name,
                                          const RegressorOptions& options) {
  const auto found = table().find(name);
  if (found == table().end()) {
    std::string known;
    for (const auto& n : regressor_names()) known += (known.empty() ? "" : ", ") + n;
    throw InvalidInput("regressor: unknown name '" + name + "'; known: " + known);
  }
  return found->second(options);
}

std::vector<std::string> regressor_names() {
  std::vector<std::string> names;
  for (const auto& entry : table()) names.push_back(entry.first);
  return names;
}

}  // namespace ilosa::gp
