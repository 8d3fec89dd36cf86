#include "hyperopt/optimization_summary.hpp"

#include <cmath>
#include <sstream>

namespace ilosa::hyperopt {

bool OptimizationSummary::usable() const {
  return is_usable(status) && std::isfinite(value) && x.size() > 0 && x.allFinite();
}

std::string OptimizationSummary::brief_report() const {
  std::ostringstream out;
  out.precision(10);
  out << optimizer << ": " << to_string(status) << ", f " << initial_value << " -> " << value
      << ", |proj grad| " << projected_gradient_norm << ", " << evaluations << " evaluations ("
      << infeasible_evaluations << " infeasible), " << iterations << " iterations, " << seconds
      << " s";
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

}  // namespace ilosa::hyperopt
