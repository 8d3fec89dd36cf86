#include "gp/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::gp {
namespace {

// Cell coordinates are packed into one key, 21 bits per dimension (D ≤ 3) or fewer for larger D;
// the offset keeps them non-negative for coordinates within ±2^20 cells of the origin.
constexpr std::int64_t kOffset = 1 << 20;

int bits_per_dimension(Eigen::Index d) {
  return static_cast<int>(std::max<Eigen::Index>(1, 63 / d));
}

}  // namespace

std::int64_t NeighbourGrid::key_of(const Eigen::Ref<const Eigen::VectorXd>& scaled) const {
  const int bits = bits_per_dimension(scaled.size());
  std::int64_t key = 0;
  for (Eigen::Index d = 0; d < scaled.size(); ++d) {
    const auto cell = static_cast<std::int64_t>(std::floor(scaled(d))) + kOffset;
    key = (key << bits) | (cell & ((std::int64_t{1} << bits) - 1));
  }
  return key;
}

void NeighbourGrid::build(const Eigen::Ref<const Eigen::MatrixXd>& X,
                          const Eigen::Ref<const Eigen::VectorXd>& scale) {
  require(scale.size() == X.cols() && (scale.array() > 0).all(),
          "neighbour grid: need one positive scale per input dimension");
  require(X.cols() <= 6, "neighbour grid: at most 6 input dimensions (3^D cells per query), got ",
          X.cols());
  inverse_scale_ = scale.cwiseInverse();
  count_ = X.rows();
  points_.resize(X.cols(), std::max<Eigen::Index>(16, X.rows()));
  points_.leftCols(count_) = (X * inverse_scale_.asDiagonal()).transpose();
  require(points_.leftCols(count_).cwiseAbs().maxCoeff() < 0.5 * kOffset,
          "neighbour grid: inputs too far from the origin for the support scale");
  sorted_.resize(static_cast<std::size_t>(count_));
  for (Eigen::Index i = 0; i < count_; ++i)
    sorted_[static_cast<std::size_t>(i)] = {key_of(points_.col(i)), i};
  std::sort(sorted_.begin(), sorted_.end());
  tail_.clear();
  scratch_.resize(X.cols());
}

void NeighbourGrid::add(const Eigen::Ref<const Eigen::VectorXd>& x) {
  ILOSA_DEMAND(x.size() == points_.rows());
  if (count_ == points_.cols()) {
    Eigen::MatrixXd bigger(points_.rows(), 2 * points_.cols());
    bigger.leftCols(count_) = points_.leftCols(count_);
    points_.swap(bigger);
  }
  points_.col(count_) = x.cwiseProduct(inverse_scale_);
  tail_.push_back(count_++);
  if (tail_.size() > 64 + sorted_.size() / 16) merge_tail();
}

void NeighbourGrid::merge_tail() {
  for (const Eigen::Index i : tail_) sorted_.emplace_back(key_of(points_.col(i)), i);
  std::sort(sorted_.begin(), sorted_.end());
  tail_.clear();
}

void NeighbourGrid::query(const Eigen::Ref<const Eigen::VectorXd>& x,
                          std::vector<Eigen::Index>& out) const {
  ILOSA_DEMAND(x.size() == points_.rows());
  out.clear();
  const Eigen::Index D = x.size();
  auto& s = scratch_;
  s = x.cwiseProduct(inverse_scale_);
  auto within = [&](Eigen::Index i) { return (points_.col(i) - s).squaredNorm() < 1.0; };
  // Enumerate the 3^D cells around x's cell through a base-3 counter.
  int cells = 1;
  for (Eigen::Index d = 0; d < D; ++d) cells *= 3;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> probe(D);
  for (int c = 0; c < cells; ++c) {
    int rest = c;
    for (Eigen::Index d = 0; d < D; ++d) {
      // The centre of the neighbouring cell, not s + offset: for s a hair below a cell
      // boundary (−5e-18) s + 1 rounds to exactly 1.0 and would probe the cell after the next.
      probe(d) = std::floor(s(d)) + static_cast<double>(rest % 3 - 1) + 0.5;
      rest /= 3;
    }
    const std::int64_t key = key_of(probe);
    auto it = std::lower_bound(sorted_.begin(), sorted_.end(),
                               std::pair<std::int64_t, Eigen::Index>{key, -1});
    for (; it != sorted_.end() && it->first == key; ++it)
      if (within(it->second)) out.push_back(it->second);
  }
  for (const Eigen::Index i : tail_)
    if (within(i)) out.push_back(i);
  std::sort(out.begin(), out.end());
}

}  // namespace ilosa::gp
