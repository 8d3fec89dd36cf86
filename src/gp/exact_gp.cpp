#include "gp/exact_gp.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "gp/exact_lml.hpp"
#include "gp/row_storage.hpp"

namespace ilosa::gp {

void ExactGpOptions::validate() const {
  jitter.validate();
  require(append_pivot_tolerance > 0 && append_pivot_tolerance < 1,
          "append_pivot_tolerance must be in (0, 1), got ", append_pivot_tolerance);
}

void validate_training_data(const Eigen::Ref<const Eigen::MatrixXd>& X,
                            const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  require(X.rows() > 0, "training data: inputs are empty (0 samples)");
  require(X.cols() > 0, "training data: inputs have 0 dimensions");
  require(Y.cols() > 0, "training data: targets have 0 outputs");
  require(X.rows() == Y.rows(), "training data: ", X.rows(), " input rows but ", Y.rows(),
          " target rows");
  for (Eigen::Index j = 0; j < X.cols(); ++j)
    for (Eigen::Index i = 0; i < X.rows(); ++i)
      require(std::isfinite(X(i, j)), "training data: input (", i, ", ", j, ") is ", X(i, j));
  for (Eigen::Index j = 0; j < Y.cols(); ++j)
    for (Eigen::Index i = 0; i < Y.rows(); ++i)
      require(std::isfinite(Y(i, j)), "training data: target (", i, ", ", j, ") is ", Y(i, j));
}

ExactGp::ExactGp(ExactGpOptions options) : options_(options) { options_.validate(); }

ExactGp::ExactGp(const ExactGp&) = default;

std::unique_ptr<Regressor> ExactGp::clone() const {
  return std::unique_ptr<Regressor>(new ExactGp(*this));
}

const kernels::Kernel& ExactGp::kernel() const {
  require(kernel_ != nullptr, "exact GP: used before fit()");
  return *kernel_;
}

void ExactGp::ensure_capacity(Eigen::Index n) {
  const Eigen::Index capacity = X_.rows();
  if (n <= capacity) return;
  const Eigen::Index grown = grown_capacity(n, capacity);
  grow_rows(X_, grown, n_);
  grow_rows(Y_, grown, n_);
  grow_rows(alpha_, grown, n_);
  Eigen::MatrixXd inverse(grown, grown);
  inverse.topLeftCorner(n_, n_) = K_inverse_.topLeftCorner(n_, n_);
  K_inverse_.swap(inverse);
  k_.conservativeResize(grown);
  v_.conservativeResize(grown);
  z_.resize(grown);
  dk_dx_.resize(grown, X_.cols());
}

void ExactGp::fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
                  const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  validate_training_data(X, Y);
  auto fitted = kernel.clone();
  fitted->bind_input_dimension(static_cast<int>(X.cols()));
  kernel_ = std::move(fitted);
  n_ = 0;
  X_.resize(0, X.cols());
  Y_.resize(0, Y.cols());
  alpha_.resize(0, Y.cols());
  K_inverse_.resize(0, 0);
  ensure_capacity(X.rows());
  X_.topRows(X.rows()) = X;
  Y_.topRows(Y.rows()) = Y;
  n_ = X.rows();
  refit_from_stored_data();
}

void ExactGp::refit_from_stored_data() {
  const auto X = X_.topRows(n_);
  Eigen::MatrixXd K;
  kernel_->gram(X, K);
  Eigen::MatrixXd L;
  report_ = factorize_with_jitter(K, options_.jitter, L);
  log_determinant_ = log_determinant_from_cholesky(L);
  alpha_.topRows(n_) = Y_.topRows(n_);
  cholesky_solve_in_place(L, alpha_.topRows(n_));
  inverse_from_cholesky_in_place(L.data(), static_cast<int>(n_), static_cast<int>(n_));
  K_inverse_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>() =
      L.triangularView<Eigen::Lower>();
}

void ExactGp::predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                            PointPrediction& out) const {
  ILOSA_DEMAND(kernel_ != nullptr && x.size() == X_.cols());
  ILOSA_DEMAND(out.mean.size() == Y_.cols() && out.variance_gradient.size() == X_.cols());
  auto k = k_.head(n_);
  auto v = v_.head(n_);
  Eigen::Ref<Eigen::MatrixXd> dk_dx(dk_dx_.topRows(n_));
  kernel_->cross_point(x, X_.topRows(n_), k, &dk_dx);
  out.mean.noalias() = alpha_.topRows(n_).transpose() * k;
  symmetric_matrix_vector(K_inverse_.data(), static_cast<int>(n_),
                          static_cast<int>(K_inverse_.outerStride()), k.data(), v.data());
  // Round-off can push the latent variance a hair below zero far inside the data: clamp.
  out.latent_variance = std::max(0.0, kernel_->prior_variance() - k.dot(v));
  out.noisy_variance = out.latent_variance + observation_noise();
  out.variance_gradient.noalias() = -2.0 * dk_dx.transpose() * v;
}

void ExactGp::predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
                      bool with_variance_gradient) const {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(X_star.cols() == X_.cols(), "predict: test inputs have ", X_star.cols(),
          " columns, the GP was fitted on ", X_.cols());
  const Eigen::Index m = X_star.rows();
  Eigen::MatrixXd K_star;
  kernel_->cross(X_star, X_.topRows(n_), K_star);  // m × n
  out.mean.noalias() = K_star * alpha_.topRows(n_);
  Eigen::MatrixXd V(m, n_);  // V = K* K⁻¹
  V.noalias() = K_star * K_inverse_.topLeftCorner(n_, n_).selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd explained = (K_star.array() * V.array()).rowwise().sum();
  out.latent_variance = (kernel_->prior_variance() - explained.array()).max(0.0).matrix();
  out.noisy_variance = out.latent_variance.array() + observation_noise();
  if (!with_variance_gradient) {
    out.variance_gradient.resize(0, 0);
    return;
  }
  out.variance_gradient.resize(m, X_.cols());
  Eigen::VectorXd k(n_);
  Eigen::MatrixXd dk_dx(n_, X_.cols());
  Eigen::Ref<Eigen::MatrixXd> dk_ref(dk_dx);
  for (Eigen::Index i = 0; i < m; ++i) {
    kernel_->cross_point(X_star.row(i).transpose(), X_.topRows(n_), k, &dk_ref);
    out.variance_gradient.row(i).noalias() = -2.0 * (dk_dx.transpose() * V.row(i).transpose());
  }
}

double ExactGp::log_marginal_likelihood() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const double data_fit = (Y_.topRows(n_).array() * alpha_.topRows(n_).array()).sum();
  const auto p = static_cast<double>(Y_.cols());
  return -0.5 * data_fit - 0.5 * p * log_determinant_ -
         0.5 * static_cast<double>(n_) * p * std::log(2.0 * kPi);
}

Eigen::VectorXd ExactGp::log_marginal_likelihood_gradient() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  Eigen::MatrixXd K_inverse = K_inverse_.topLeftCorner(n_, n_).selfadjointView<Eigen::Lower>();
  return lml_gradient_from_inverse(*kernel_, X_.topRows(n_), alpha_.topRows(n_), K_inverse);
}

void ExactGp::append(const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require_appendable(x, y, X_.cols(), Y_.cols());
  ensure_capacity(n_ + 1);
  const Eigen::Index n = n_;
  auto k = k_.head(n);
  auto b = v_.head(n);
  kernel_->cross_point(x, X_.topRows(n), k, nullptr);
  const double k_self = kernel_->prior_variance() + observation_noise();
  symmetric_matrix_vector(K_inverse_.data(), static_cast<int>(n),
                          static_cast<int>(K_inverse_.outerStride()), k.data(), b.data());
  const double pivot = k_self - k.dot(b);  // Schur complement = (new Cholesky diagonal)²
  X_.row(n) = x.transpose();
  Y_.row(n) = y.transpose();
  n_ = n + 1;
  if (!(pivot > options_.append_pivot_tolerance * k_self)) {
    ++refactorizations_on_append_;
    refit_from_stored_data();
    return;
  }
  // Block inverse: [K k; kᵀ κ]⁻¹ = [K⁻¹ + b bᵀ/s, −b/s; −bᵀ/s, 1/s] with b = K⁻¹k, s = pivot.
  const Eigen::RowVectorXd c = (y.transpose() - k.transpose() * alpha_.topRows(n)) / pivot;
  K_inverse_.topLeftCorner(n, n).selfadjointView<Eigen::Lower>().rankUpdate(b, 1.0 / pivot);
  K_inverse_.row(n).head(n) = -b.transpose() / pivot;
  K_inverse_(n, n) = 1.0 / pivot;
  alpha_.topRows(n).noalias() -= b * c;
  alpha_.row(n) = c;
  log_determinant_ += std::log(pivot);
}

void ExactGp::add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(dY.rows() == n_ && dY.cols() == Y_.cols(), "add_to_targets: dY is ", dY.rows(), " x ",
          dY.cols(), ", the targets are ", n_, " x ", Y_.cols());
  require(dY.allFinite(), "add_to_targets: dY must be finite");
  Y_.topRows(n_) += dY;
  // One symmetric matrix-vector product per changed column (a correction often changes only a
  // few of the outputs): BLAS dsymv reads K⁻¹ at memory speed, where Eigen's self-adjoint
  // matrix product with a handful of columns is several times slower.
  auto z = z_.head(n_);
  for (Eigen::Index c = 0; c < dY.cols(); ++c) {
    if (dY.col(c).isZero(0)) continue;
    symmetric_matrix_vector(K_inverse_.data(), static_cast<int>(n_),
                            static_cast<int>(K_inverse_.outerStride()), dY.col(c).data(), z.data());
    alpha_.col(c).head(n_) += z;
  }
}

void ExactGp::add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                      const Eigen::Ref<const Eigen::VectorXd>& e) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(w.size() == n_ && e.size() == Y_.cols(), "add_rank_one_to_targets: w has ", w.size(),
          " entries and e ", e.size(), ", the GP has ", n_, " samples and ", Y_.cols(), " outputs");
  require(w.allFinite() && e.allFinite(), "add_rank_one_to_targets: w and e must be finite");
  auto z = z_.head(n_);
  symmetric_matrix_vector(K_inverse_.data(), static_cast<int>(n_),
                          static_cast<int>(K_inverse_.outerStride()), w.data(), z.data());
  Y_.topRows(n_).noalias() += w * e.transpose();
  alpha_.topRows(n_).noalias() += z * e.transpose();
}

void ExactGp::add_solved_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                             const Eigen::Ref<const Eigen::VectorXd>& K_inverse_w,
                                             const Eigen::Ref<const Eigen::VectorXd>& e) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(w.size() == n_ && K_inverse_w.size() == n_ && e.size() == Y_.cols(),
          "add_solved_rank_one_to_targets: w has ", w.size(), " entries, K⁻¹w ", K_inverse_w.size(),
          " and e ", e.size(), ", the GP has ", n_, " samples and ", Y_.cols(), " outputs");
  require(w.allFinite() && K_inverse_w.allFinite() && e.allFinite(),
          "add_solved_rank_one_to_targets: w, K⁻¹w and e must be finite");
  Y_.topRows(n_).noalias() += w * e.transpose();
  alpha_.topRows(n_).noalias() += K_inverse_w * e.transpose();
}

void ExactGp::add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(i >= 0 && i < n_ && dy.size() == Y_.cols(), "add_to_target_row: row ", i, " of ", n_,
          " with ", dy.size(), " values for ", Y_.cols(), " outputs");
  require(dy.allFinite(), "add_to_target_row: dy must be finite");
  // Column i of the symmetric K⁻¹ from its lower triangle: row i left of the diagonal, then
  // column i from the diagonal down.
  auto z = z_.head(n_);
  z.head(i) = K_inverse_.row(i).head(i).transpose();
  z.tail(n_ - i) = K_inverse_.col(i).segment(i, n_ - i);
  Y_.row(i) += dy.transpose();
  alpha_.topRows(n_).noalias() += z * dy.transpose();
}

void ExactGp::mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::VectorXd> out) const {
  ILOSA_DEMAND(kernel_ != nullptr && x.size() == X_.cols() && out.size() == n_);
  auto k = k_.head(n_);
  kernel_->cross_point(x, X_.topRows(n_), k, nullptr);
  symmetric_matrix_vector(K_inverse_.data(), static_cast<int>(n_),
                          static_cast<int>(K_inverse_.outerStride()), k.data(), out.data());
}

PointPrediction Regressor::make_point_prediction() const {
  PointPrediction p;
  p.mean.setZero(output_dimension());
  p.variance_gradient.setZero(input_dimension());
  return p;
}

// A regressor without point weights is never asked for them (has_point_weights() is false).
Eigen::Ref<const Eigen::VectorXd> Regressor::last_point_weights() const {
  detail::demand_failed("has_point_weights()", __FILE__, __LINE__);
}

void Regressor::add_solved_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>&,
                                               const Eigen::Ref<const Eigen::VectorXd>&,
                                               const Eigen::Ref<const Eigen::VectorXd>&) {
  detail::demand_failed("has_point_weights()", __FILE__, __LINE__);
}

}  // namespace ilosa::gp
