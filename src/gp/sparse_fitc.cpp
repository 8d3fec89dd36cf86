#include "gp/sparse_fitc.hpp"

#include <algorithm>
#include <cmath>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "gp/row_storage.hpp"
#include "gp/sparse_inducing.hpp"

namespace ilosa::gp {

SparseFitc::SparseFitc(SparseFitcOptions options) : options_(std::move(options)) {
  options_.validate();
}

SparseFitc::SparseFitc(const SparseFitc&) = default;

std::unique_ptr<Regressor> SparseFitc::clone() const {
  return std::unique_ptr<Regressor>(new SparseFitc(*this));
}

const kernels::Kernel& SparseFitc::kernel() const {
  require(kernel_ != nullptr, "sparse-fitc: used before fit()");
  return *kernel_;
}

void SparseFitc::ensure_capacity(Eigen::Index n) {
  const Eigen::Index capacity = X_.rows();
  if (n <= capacity) return;
  const Eigen::Index grown = grown_capacity(n, capacity);
  grow_rows(X_, grown, n_);
  grow_rows(Y_, grown, n_);
  grow_rows(lambda_, grown, n_);
}

void SparseFitc::whitened_cross(Eigen::Index start, Eigen::Index rows, Eigen::MatrixXd& Kfu,
                                Eigen::MatrixXd& V) const {
  kernel_->cross(X_.middleRows(start, rows), post_.Z, Kfu);
  V = Kfu.transpose();
  lower_triangular_solve_in_place(post_.L, V);
}

void SparseFitc::fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
                     const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  validate_training_data(X, Y);
  auto fitted = kernel.clone();
  fitted->bind_input_dimension(static_cast<int>(X.cols()));
  require(fitted->noise_variance() > 0, "sparse-fitc: the kernel '", fitted->to_string(),
          "' has no white noise (noise variance ", fitted->noise_variance(),
          "); a sparse GP needs one (add '+white')");
  if (options_.inducing_inputs.size() > 0) {
    require(options_.inducing_inputs.cols() == X.cols(), "sparse-fitc: inducing_inputs have ",
            options_.inducing_inputs.cols(), " columns, the data ", X.cols());
    post_.Z = options_.inducing_inputs;
  } else {
    post_.Z =
        gather_rows(X, select_inducing_indices(options_.selection, *fitted, X, options_.inducing));
  }
  kernel_ = std::move(fitted);
  noise_ = kernel_->noise_variance();
  const Eigen::Index m = post_.Z.rows();
  Eigen::MatrixXd Kuu;
  kernel_->cross(post_.Z, post_.Z, Kuu);
  report_ = factorize_with_jitter(Kuu, options_.jitter, post_.L);
  post_.L.triangularView<Eigen::StrictlyUpper>().setZero();

  n_ = 0;
  X_.resize(0, X.cols());
  Y_.resize(0, Y.cols());
  lambda_.resize(0);
  ensure_capacity(X.rows());
  X_.topRows(X.rows()) = X;
  Y_.topRows(Y.rows()) = Y;
  n_ = X.rows();

  const double prior = kernel_->prior_variance();
  post_.AAt.setZero(m, m);
  post_.w.setZero(m, Y.cols());
  sum_log_lambda_ = 0;
  Eigen::MatrixXd Kfu, V;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    whitened_cross(start, rows, Kfu, V);
    // λ_f = k(x,x) − ‖v_f‖² + σ²; the difference is ≥ 0 but may round below it at Z.
    auto lambda = lambda_.segment(start, rows);
    lambda = ((prior - V.colwise().squaredNorm().array()).max(0.0) + noise_).matrix().transpose();
    sum_log_lambda_ += lambda.array().log().sum();
    post_.w.noalias() +=
        V * (Y.middleRows(start, rows).array().colwise() / lambda.array()).matrix();
    V.array().rowwise() /= lambda.array().sqrt().transpose();
    symmetric_rank_update(V, post_.AAt);
  }
  post_.AAt.triangularView<Eigen::StrictlyUpper>() = post_.AAt.transpose();
  recompute_target_energy();
  post_.factor_B("sparse-fitc");
  post_.size_workspace(X.cols());
  post_.update_predictor();
}

void SparseFitc::recompute_target_energy() {
  target_energy_ =
      (Y_.topRows(n_).rowwise().squaredNorm().array() / lambda_.head(n_).array()).sum();
}

void SparseFitc::predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                               PointPrediction& out) const {
  ILOSA_DEMAND(kernel_ != nullptr);
  post_.predict_point(*kernel_, noise_, x, out);
}

void SparseFitc::predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
                         bool with_variance_gradient) const {
  ILOSA_DEMAND(kernel_ != nullptr);
  post_.predict(*kernel_, noise_, X_star, out, with_variance_gradient);
}

double SparseFitc::log_marginal_likelihood() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const double n = static_cast<double>(n_), p = static_cast<double>(Y_.cols());
  const Eigen::MatrixXd Bw = post_.B_inverse.selfadjointView<Eigen::Lower>() * post_.w;
  const double explained = (post_.w.array() * Bw.array()).sum();
  return -0.5 * n * p * std::log(2.0 * kPi) - 0.5 * p * (post_.log_det_B + sum_log_lambda_) -
         0.5 * (target_energy_ - explained);
}

Eigen::VectorXd SparseFitc::log_marginal_likelihood_gradient() const {
  // d log p = ½ tr(R dK), R = ααᵀ − P K⁻¹, K = Q + Λ; with V_u = K_uu⁻¹K_uf and R̃ = R − diag R
  // the weights are W_uf = V_u R̃, W_uu = −½ V_u R̃ V_uᵀ, and ½ Σ_f R_ff for ∂k(x,x) and ∂σ².
  // Using V_u α = β, V_u K⁻¹ = L⁻ᵀ B⁻¹ V Λ⁻¹ and V_u K⁻¹ V_uᵀ = C (docs/sparse-gp.md):
  //   W_uf = β αᵀ − L⁻ᵀ (B⁻¹ V P Λ⁻¹ + V diag R),   W_uu = −½ ββᵀ + (P/2) C + ½ L⁻ᵀ D L⁻¹,
  //   D = V diag(R) Vᵀ,   R_ff = ‖α_f‖² − P (1/λ_f − v_fᵀ B⁻¹ v_f / λ_f²).
  ILOSA_DEMAND(kernel_ != nullptr);
  const Eigen::Index m = post_.Z.rows(), num = kernel_->num_hyperparameters();
  const double p = static_cast<double>(Y_.cols());
  Eigen::VectorXd d_prior, d_noise;
  kernel_diagonal_gradients(*kernel_, post_.Z.row(0), d_prior, d_noise);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(num), part(num);
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd Kfu, V, T, S, alpha, W_uf;
  Eigen::VectorXd R;
  double sum_R = 0;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    whitened_cross(start, rows, Kfu, V);
    const auto lambda = lambda_.segment(start, rows).array();
    T.noalias() = post_.B_inverse.selfadjointView<Eigen::Lower>() * V;
    alpha = Y_.middleRows(start, rows);
    alpha.noalias() -= Kfu * post_.beta;
    alpha.array().colwise() /= lambda;
    const Eigen::ArrayXd quad = (V.array() * T.array()).colwise().sum().transpose();
    R = (alpha.rowwise().squaredNorm().array() - p * (1.0 / lambda - quad / lambda.square()))
            .matrix();
    sum_R += R.sum();
    S = V * R.asDiagonal();
    multiply_transposed(1.0, S, V, 1.0, D);
    S.noalias() += T * (p / lambda).matrix().asDiagonal();
    post_.L.triangularView<Eigen::Lower>().transpose().solveInPlace(S);
    W_uf.noalias() = post_.beta * alpha.transpose();
    W_uf -= S;
    kernel_->contract_cross_gradients(post_.Z, X_.middleRows(start, rows), W_uf, part);
    gradient += part;
  }
  // W_uu = −½ ββᵀ + (P/2) C + ½ L⁻ᵀ D L⁻¹.
  post_.L.triangularView<Eigen::Lower>().transpose().solveInPlace(D);
  Eigen::MatrixXd W_uu = D.transpose();
  post_.L.triangularView<Eigen::Lower>().transpose().solveInPlace(W_uu);
  const Eigen::MatrixXd C = post_.C.selfadjointView<Eigen::Lower>();
  W_uu = (0.25 * (W_uu + W_uu.transpose()) + 0.5 * p * C).eval();
  W_uu.noalias() -= 0.5 * post_.beta * post_.beta.transpose();
  // K_uu is a cross matrix: its gram contraction's tr(W_uu) ∂σ² is removed.
  kernel_->contract_gram_gradients(post_.Z, W_uu, part);
  gradient += part - W_uu.trace() * d_noise;
  gradient += 0.5 * sum_R * (d_prior + d_noise);
  return gradient;
}

void SparseFitc::append(const Eigen::Ref<const Eigen::VectorXd>& x,
                        const Eigen::Ref<const Eigen::VectorXd>& y) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require_appendable(x, y, X_.cols(), Y_.cols());
  ensure_capacity(n_ + 1);
  X_.row(n_) = x.transpose();
  Y_.row(n_) = y.transpose();
  auto& a = post_.v;
  kernel_->cross_point(x, post_.Z, a, nullptr);
  post_.L.triangularView<Eigen::Lower>().solveInPlace(a);
  const double lambda = std::max(0.0, kernel_->prior_variance() - a.squaredNorm()) + noise_;
  lambda_(n_) = lambda;
  ++n_;
  sum_log_lambda_ += std::log(lambda);
  target_energy_ += y.squaredNorm() / lambda;
  const double s = std::sqrt(lambda);
  a /= s;
  post_.append_column(a, y / s);
}

void SparseFitc::add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(dY.rows() == n_ && dY.cols() == Y_.cols(), "add_to_targets: dY is ", dY.rows(), " x ",
          dY.cols(), ", the targets are ", n_, " x ", Y_.cols());
  require(dY.allFinite(), "add_to_targets: dY must be finite");
  // w = V Λ⁻¹ Y is linear in Y.
  Eigen::MatrixXd Kfu, V;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    whitened_cross(start, rows, Kfu, V);
    post_.w.noalias() +=
        V * (dY.middleRows(start, rows).array().colwise() / lambda_.segment(start, rows).array())
                .matrix();
  }
  Y_.topRows(n_) += dY;
  recompute_target_energy();
  post_.update_beta();
}

void SparseFitc::add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                         const Eigen::Ref<const Eigen::VectorXd>& e) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(w.size() == n_ && e.size() == Y_.cols(), "add_rank_one_to_targets: w has ", w.size(),
          " entries and e ", e.size(), ", the GP has ", n_, " samples and ", Y_.cols(), " outputs");
  require(w.allFinite() && e.allFinite(), "add_rank_one_to_targets: w and e must be finite");
  Eigen::VectorXd g = Eigen::VectorXd::Zero(post_.Z.rows());
  Eigen::MatrixXd Kfu, V;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    whitened_cross(start, rows, Kfu, V);
    g.noalias() +=
        V * (w.segment(start, rows).array() / lambda_.segment(start, rows).array()).matrix();
  }
  post_.w.noalias() += g * e.transpose();
  Y_.topRows(n_).noalias() += w * e.transpose();
  recompute_target_energy();
  post_.update_beta();
}

void SparseFitc::add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(i >= 0 && i < n_ && dy.size() == Y_.cols(), "add_to_target_row: row ", i, " of ", n_,
          " with ", dy.size(), " values for ", Y_.cols(), " outputs");
  require(dy.allFinite(), "add_to_target_row: dy must be finite");
  auto& v = post_.u;
  kernel_->cross_point(X_.row(i).transpose(), post_.Z, v, nullptr);
  post_.L.triangularView<Eigen::Lower>().solveInPlace(v);
  const double lambda = lambda_(i);
  post_.w.noalias() += v * dy.transpose() / lambda;
  target_energy_ -= Y_.row(i).squaredNorm() / lambda;
  Y_.row(i) += dy.transpose();
  target_energy_ += Y_.row(i).squaredNorm() / lambda;
  post_.update_beta();
}

void SparseFitc::mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> out) const {
  ILOSA_DEMAND(kernel_ != nullptr && out.size() == n_);
  // c_f = k_fᵀ L⁻ᵀ B⁻¹ L⁻¹ k_u(x) / λ_f.
  Eigen::VectorXd t(post_.Z.rows());
  post_.whitened_weights(*kernel_, x, t);
  post_.L.triangularView<Eigen::Lower>().transpose().solveInPlace(t);
  Eigen::MatrixXd Kfu;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    kernel_->cross(X_.middleRows(start, rows), post_.Z, Kfu);
    out.segment(start, rows).noalias() = Kfu * t;
    out.segment(start, rows).array() /= lambda_.segment(start, rows).array();
  }
}

}  // namespace ilosa::gp
