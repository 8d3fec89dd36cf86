#include "gp/sparse_inducing.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"

namespace ilosa::gp {
namespace {

std::vector<Eigen::Index> subsample(Eigen::Index n, Eigen::Index m) {
  std::vector<Eigen::Index> indices(static_cast<std::size_t>(m));
  for (Eigen::Index k = 0; k < m; ++k) {
    // Evenly spaced, first and last sample included; distinct because m ≤ n.
    indices[static_cast<std::size_t>(k)] =
        m == 1 ? 0
               : static_cast<Eigen::Index>(
                     std::llround(static_cast<double>(k) * static_cast<double>(n - 1) /
                                  static_cast<double>(m - 1)));
  }
  return indices;
}

std::vector<Eigen::Index> greedy_variance(const kernels::Kernel& kernel,
                                          const Eigen::Ref<const Eigen::MatrixXd>& X,
                                          Eigen::Index m) {
  const Eigen::Index n = X.rows();
  // Pivoted incomplete Cholesky: L (n × m) with K ≈ L Lᵀ on the chosen columns; the residual
  // diagonal d_i = k(x_i, x_i) − Σ_j L_ij² is the variance the chosen set leaves unexplained.
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, m);
  Eigen::VectorXd residual = Eigen::VectorXd::Constant(n, kernel.prior_variance());
  Eigen::VectorXd column(n);
  std::vector<Eigen::Index> chosen;
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  for (Eigen::Index j = 0; j < m; ++j) {
    Eigen::Index pivot = -1;
    double best = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!taken[static_cast<std::size_t>(i)] && residual(i) > best) {
        best = residual(i);
        pivot = i;
      }
    chosen.push_back(pivot);
    taken[static_cast<std::size_t>(pivot)] = 1;
    // Once the residual is at round-off level the remaining picks add nothing; they are still
    // distinct training inputs (ties go to the lowest index) and the column is left at zero.
    if (!(best > 1e-12 * kernel.prior_variance())) continue;
    kernel.cross_point(X.row(pivot).transpose(), X, column, nullptr);
    if (j > 0) column.noalias() -= L.leftCols(j) * L.row(pivot).head(j).transpose();
    L.col(j) = column / std::sqrt(best);
    residual -= L.col(j).cwiseAbs2();
  }
  return chosen;
}

}  // namespace

std::vector<std::string> inducing_selection_names() { return {"greedy-variance", "subsample"}; }

std::vector<Eigen::Index> select_inducing_indices(const std::string& method,
                                                  const kernels::Kernel& kernel,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                  Eigen::Index M) {
  require(M >= 1, "inducing: the number of inducing inputs must be at least 1, got ", M);
  require(X.rows() >= 1, "inducing: no training inputs to choose from");
  const Eigen::Index m = std::min(M, X.rows());
  if (method == "subsample") return subsample(X.rows(), m);
  if (method == "greedy-variance") return greedy_variance(kernel, X, m);
  throw InvalidInput("inducing: unknown selection '" + method +
                     "'; known: greedy-variance, subsample");
}

Eigen::MatrixXd gather_rows(const Eigen::Ref<const Eigen::MatrixXd>& X,
                            const std::vector<Eigen::Index>& indices) {
  Eigen::MatrixXd Z(static_cast<Eigen::Index>(indices.size()), X.cols());
  for (std::size_t k = 0; k < indices.size(); ++k)
    Z.row(static_cast<Eigen::Index>(k)) = X.row(indices[k]);
  return Z;
}

}  // namespace ilosa::gp
