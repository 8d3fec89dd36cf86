#pragma once
// Optimiser backends by name, for configs and the CLI. The built-in entries are added in
// registry.cpp (one line per backend) when the registry is first used, rather than by
// self-registering statics, which a static library would drop.
#include <memory>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "hyperopt/optimizer.hpp"
#include "hyperopt/optimizer_options.hpp"

namespace ilosa::hyperopt {

using OptimizerRegistry = Registry<std::unique_ptr<Optimizer>(const OptimizerOptions&)>;
/// The backends by name, open to add() from a user's code.
OptimizerRegistry& optimizer_registry();

/// Builds the named backend ("nlopt-lbfgs", "ceres-lbfgs"). Throws InvalidInput listing the
/// known names for an unknown one, and naming the field for invalid options.
std::unique_ptr<Optimizer> make_optimizer(const std::string& name,
                                          const OptimizerOptions& options = {});

/// The known names, sorted.
std::vector<std::string> optimizer_names();

}  // namespace ilosa::hyperopt
