#include "gp/regressor_registry.hpp"

#include "common/errors.hpp"
#include "gp/sparse_fitc.hpp"

namespace ilosa::gp {

RegressorRegistry& regressor_registry() {
  static RegressorRegistry registry("regressor", [](RegressorRegistry& r) {
    r.add("compact", "compact-support GP on a sparse Cholesky factor (needs a wendland kernel)",
          [](const RegressorOptions& o) { return std::make_unique<CompactGp>(o.compact); });
    r.add("exact", "the exact GP (dense Cholesky), O(N^3) to fit",
          [](const RegressorOptions& o) { return std::make_unique<ExactGp>(o.exact); });
    r.add("sparse-fitc", "inducing-point GP, FITC approximation (M inducing inputs)",
          [](const RegressorOptions& o) { return std::make_unique<SparseFitc>(o.sparse); });
    r.add("sparse-vfe", "inducing-point GP, Titsias' variational bound (M inducing inputs)",
          [](const RegressorOptions& o) { return std::make_unique<SparseVfe>(o.sparse); });
  });
  return registry;
}

void RegressorOptions::validate() const {
  exact.validate();
  sparse.validate();
  compact.validate();
}

std::unique_ptr<Regressor> make_regressor(const std::string& name,
                                          const RegressorOptions& options) {
  return regressor_registry().make(name, options);
}

RegressorCapabilities regressor_capabilities(const std::string& name) {
  const auto regressor = make_regressor(name);
  return {regressor->uses_inducing_inputs(), regressor->has_dense_exact_likelihood()};
}

std::vector<std::string> regressor_names() { return regressor_registry().names(); }

}  // namespace ilosa::gp
