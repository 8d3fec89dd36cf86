#pragma once
// Regressors by name, for configs and the CLI ("compact", "exact", "sparse-fitc", "sparse-vfe").
// The built-in entries are added in regressor_registry.cpp (one line per regressor).
#include <memory>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "gp/compact_gp.hpp"
#include "gp/exact_gp.hpp"
#include "gp/regressor.hpp"
#include "gp/sparse_vfe.hpp"

namespace ilosa::gp {

/// The options of every registered regressor; each reads its own part.
struct RegressorOptions {
  ExactGpOptions exact;
  SparseVfeOptions sparse;  ///< sparse-vfe and sparse-fitc
  CompactGpOptions compact;
  void validate() const;
};

using RegressorRegistry = Registry<std::unique_ptr<Regressor>(const RegressorOptions&)>;
/// The regressors by name, open to add() from a user's code.
RegressorRegistry& regressor_registry();

/// Builds the named regressor, unfitted. Throws InvalidInput listing the known names for an
/// unknown one, and naming the field for invalid options.
std::unique_ptr<Regressor> make_regressor(const std::string& name,
                                          const RegressorOptions& options = {});

/// What training asks of a regressor before it builds one: the capabilities of the named
/// regressor (Regressor::uses_inducing_inputs, has_dense_exact_likelihood), asked through the
/// interface of one made by the registry. Throws InvalidInput listing the known names.
struct RegressorCapabilities {
  bool uses_inducing_inputs = false;
  bool has_dense_exact_likelihood = false;
};
RegressorCapabilities regressor_capabilities(const std::string& name);

/// The known names, sorted.
std::vector<std::string> regressor_names();

}  // namespace ilosa::gp
