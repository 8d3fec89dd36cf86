#include "hyperopt/optimizer.hpp"

#include "common/errors.hpp"

namespace ilosa::hyperopt {

void validate_problem(const Objective& f, const Bounds& bounds, const Eigen::VectorXd& x0) {
  bounds.validate();
  require(f.dimension() == bounds.dimension(), "objective dimension ", f.dimension(),
          " does not match the bounds' dimension ", bounds.dimension());
  bounds.require_inside(x0, "x0");
}

}  // namespace ilosa::hyperopt
