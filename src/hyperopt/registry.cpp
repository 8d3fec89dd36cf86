#include "hyperopt/registry.hpp"

#include "common/errors.hpp"
#include "hyperopt/ceres_lbfgs.hpp"
#include "hyperopt/nlopt_lbfgs.hpp"

namespace ilosa::hyperopt {

OptimizerRegistry& optimizer_registry() {
  static OptimizerRegistry registry("optimizer", [](OptimizerRegistry& r) {
    r.add(kCeresLbfgsName, "Ceres' line-search L-BFGS on the logistic box", &make_ceres_lbfgs);
    r.add(kNloptLbfgsName, "NLopt's bound-constrained L-BFGS", &make_nlopt_lbfgs);
  });
  return registry;
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name,
                                          const OptimizerOptions& options) {
  return optimizer_registry().make(name, options);
}

std::vector<std::string> optimizer_names() { return optimizer_registry().names(); }

}  // namespace ilosa::hyperopt
