#pragma once
// A uniform grid over inputs scaled so that the search radius is 1: cells of side 1, so the
// points within distance 1 of x lie in the 3^D cells around x's cell. Cells are kept as a sorted
// array of (cell key, point) pairs; a query binary-searches each of the 3^D cells, O(3^D log N +
// k), and allocates nothing once `out` has the capacity. Points added after the build go to a
// small unsorted tail scanned linearly, and are merged into the sorted array when the tail is
// long (amortised O(log N) per insertion).
//
// Used by the compact regressor: a Wendland kernel vanishes beyond r = 1 in the scaled distance,
// so its neighbours are exactly the points of this search.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ilosa::gp {

class NeighbourGrid {
 public:
  /// `scale` (D) divides each input dimension (the kernel's support length scales).
  void build(const Eigen::Ref<const Eigen::MatrixXd>& X,
             const Eigen::Ref<const Eigen::VectorXd>& scale);
  /// Adds the next point (its index is size()).
  void add(const Eigen::Ref<const Eigen::VectorXd>& x);
  /// Indices of the points with scaled distance < 1 to x, ascending, into `out` (cleared first).
  void query(const Eigen::Ref<const Eigen::VectorXd>& x, std::vector<Eigen::Index>& out) const;
  Eigen::Index size() const { return count_; }

 private:
  std::int64_t key_of(const Eigen::Ref<const Eigen::VectorXd>& scaled) const;
  void merge_tail();

  Eigen::VectorXd inverse_scale_;
  Eigen::MatrixXd points_;  // scaled inputs, D × capacity (column per point)
  Eigen::Index count_ = 0;
  std::vector<std::pair<std::int64_t, Eigen::Index>> sorted_;  // by cell key
  std::vector<Eigen::Index> tail_;
  mutable Eigen::VectorXd scratch_;
};

}  // namespace ilosa::gp
