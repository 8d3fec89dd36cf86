#include "hyperopt/optimizer_options.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::hyperopt {
namespace {

void require_tolerance(double value, const char* field) {
  require(std::isfinite(value) && value >= 0, "OptimizerOptions.", field,
          " must be finite and >= 0, got ", value);
}

}  // namespace

void OptimizerOptions::validate() const {
  require(max_evaluations >= 1, "OptimizerOptions.max_evaluations must be >= 1, got ",
          max_evaluations);
  require_tolerance(relative_function_tolerance, "relative_function_tolerance");
  require_tolerance(relative_parameter_tolerance, "relative_parameter_tolerance");
  require_tolerance(gradient_tolerance, "gradient_tolerance");
  require(lbfgs_memory >= 1 && lbfgs_memory <= 1000,
          "OptimizerOptions.lbfgs_memory must be in [1, 1000], got ", lbfgs_memory);
  // NaN fails the comparison, so it is rejected too.
  require(max_seconds > 0, "OptimizerOptions.max_seconds must be > 0, got ", max_seconds);
}

}  // namespace ilosa::hyperopt
