#pragma once
// Databases that grow one sample at a time keep spare rows: the first `valid` rows hold data,
// and the storage at least doubles when it runs out, so that appends cost amortised O(row).
// Shared by the regressors and the learner's own databases.
#include <algorithm>

#include <Eigen/Core>

#include "common/errors.hpp"

namespace ilosa::gp {

/// The number of rows to grow to when `needed` rows do not fit in `capacity`.
inline Eigen::Index grown_capacity(Eigen::Index needed, Eigen::Index capacity) {
  return std::max<Eigen::Index>({needed, 2 * capacity, 16});
}

/// Reallocates `m` to `rows` rows (if it has fewer), keeping its first `valid` rows.
inline void grow_rows(Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index valid) {
  if (m.rows() >= rows) return;
  Eigen::MatrixXd bigger(rows, m.cols());
  bigger.topRows(valid) = m.topRows(valid);
  m.swap(bigger);
}

/// The same for a vector.
inline void grow_rows(Eigen::VectorXd& v, Eigen::Index rows, Eigen::Index valid) {
  if (v.size() >= rows) return;
  Eigen::VectorXd bigger(rows);
  bigger.head(valid) = v.head(valid);
  v.swap(bigger);
}

/// The checks every regressor's append() makes on a new sample (x: one input row, y: one
/// target row); throws ilosa::InvalidInput naming what is wrong.
inline void require_appendable(const Eigen::Ref<const Eigen::VectorXd>& x,
                               const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Index inputs,
                               Eigen::Index outputs) {
  require(x.size() == inputs, "append: x has ", x.size(), " entries, the GP has ", inputs,
          " input dimensions");
  require(y.size() == outputs, "append: y has ", y.size(), " entries, the GP has ", outputs,
          " outputs");
  require(x.allFinite() && y.allFinite(), "append: x and y must be finite");
}

}  // namespace ilosa::gp
