#pragma once
// Choosing the M inducing inputs Z of a sparse GP from the N training inputs X (rows of X).
//
//  * "subsample": M rows evenly spaced by index. Demonstrations are recorded as time series, so
//    even spacing in the sample index is even spacing along the demonstrations.
//  * "greedy-variance": greedy maximisation of the residual prior variance k(x,x) − Q(x,x) of
//    the points not yet chosen (a pivoted incomplete Cholesky of K(X, X), O(N M²)); each pick is
//    the training input the current inducing set explains worst.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kernels/kernel.hpp"

namespace ilosa::gp {

/// The known selection names, sorted.
std::vector<std::string> inducing_selection_names();

/// Indices (into the rows of X, ascending for "subsample", in pick order for "greedy-variance")
/// of min(M, N) distinct inducing inputs. Throws InvalidInput for an unknown method (listing the
/// known ones) or M < 1.
std::vector<Eigen::Index> select_inducing_indices(const std::string& method,
                                                  const kernels::Kernel& kernel,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& X,
                                                  Eigen::Index M);

/// The rows of X at `indices`.
Eigen::MatrixXd gather_rows(const Eigen::Ref<const Eigen::MatrixXd>& X,
                            const std::vector<Eigen::Index>& indices);

}  // namespace ilosa::gp
