#include "gp/compact_gp.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include <cholmod.h>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "gp/row_storage.hpp"

namespace ilosa::gp {

// --- support of the kernel -------------------------------------------------------------------
namespace {

// Far outside any support: rows of the padded workspace that contribute k = 0.
constexpr double kFarAway = 1e6;

}  // namespace

Eigen::VectorXd compact_support_scales(const kernels::Kernel& kernel, int dimension) {
  const kernels::KernelSupport s = kernel.support(dimension);
  require(s.kind == kernels::KernelSupport::Kind::kCompact, "compact: the kernel '",
          kernel.to_string(),
          "' has no compact support; use a wendland kernel, e.g. "
          "'const*wendland(ard,length_scale=0.05)+white'");
  return s.radii;
}

// --- CHOLMOD state (kept out of the header) --------------------------------------------------
struct CompactGp::Cholmod {
  cholmod_common common{};
  cholmod_sparse* K = nullptr;  // lower triangle of K + σ²I + jitter, sorted columns
  cholmod_factor* L = nullptr;
  Cholmod() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.print = 0;
  }
  ~Cholmod() {
    if (L) cholmod_free_factor(&L, &common);
    if (K) cholmod_free_sparse(&K, &common);
    cholmod_finish(&common);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;
  /// A deep copy in a workspace of its own (what a copied CompactGp holds).
  std::unique_ptr<Cholmod> clone() const {
    auto copy = std::make_unique<Cholmod>();
    copy->K = cholmod_copy_sparse(K, &copy->common);
    copy->L = cholmod_copy_factor(L, &copy->common);
    return copy;
  }
};

void CompactGpOptions::validate() const {
  require(std::isfinite(jitter) && jitter >= 0, "compact: jitter must be >= 0, got ", jitter);
  require(trace_probes >= 1 && trace_probes <= 100000,
          "compact: trace_probes must be in [1, 100000], got ", trace_probes);
}

CompactGp::CompactGp(CompactGpOptions options) : options_(options) { options_.validate(); }
CompactGp::~CompactGp() = default;

CompactGp::CompactGp(const CompactGp&) = default;

std::unique_ptr<Regressor> CompactGp::clone() const {
  return std::unique_ptr<Regressor>(new CompactGp(*this));
}

const kernels::Kernel& CompactGp::kernel() const {
  require(kernel_ != nullptr, "compact: used before fit()");
  return *kernel_;
}

double CompactGp::observation_noise() const { return kernel().noise_variance() + options_.jitter; }

long CompactGp::factor_nonzeros() const {
  if (!cholmod_ || !cholmod_->L) return 0;
  const cholmod_factor* L = cholmod_->L;
  if (!L->is_super) return static_cast<long>(L->nzmax);
  long count = 0;
  const int* super = static_cast<const int*>(L->super);
  const int* pi = static_cast<const int*>(L->pi);
  for (std::size_t s = 0; s < L->nsuper; ++s) {
    const long columns = super[s + 1] - super[s], rows = pi[s + 1] - pi[s];
    count += columns * rows - columns * (columns - 1) / 2;
  }
  return count;
}

void CompactGp::fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
                    const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  validate_training_data(X, Y);
  auto fitted = kernel.clone();
  fitted->bind_input_dimension(static_cast<int>(X.cols()));
  support_scale_ = compact_support_scales(*fitted, static_cast<int>(X.cols()));
  kernel_ = std::move(fitted);
  X_ = X;
  Y_ = Y;
  grid_.build(X_, support_scale_);
  factorise();
  alpha_ = solve(Y_);
}

void CompactGp::factorise() {
  const Eigen::Index n = X_.rows(), d = X_.cols();
  auto state = std::make_unique<Cholmod>();
  cholmod_common* c = &state->common;
  // The lower triangle, column by column: the neighbours j ≥ i of each sample i.
  std::vector<int> rows, columns;
  std::vector<double> values;
  std::vector<Eigen::Index> near;
  Eigen::MatrixXd near_X;
  Eigen::VectorXd k;
  const double diagonal_extra = kernel_->noise_variance() + options_.jitter;
  for (Eigen::Index i = 0; i < n; ++i) {
    grid_.query(X_.row(i).transpose(), near);
    near.erase(near.begin(), std::lower_bound(near.begin(), near.end(), i));
    const auto m = static_cast<Eigen::Index>(near.size());
    near_X.resize(m, d);
    for (Eigen::Index a = 0; a < m; ++a) near_X.row(a) = X_.row(near[static_cast<std::size_t>(a)]);
    k.resize(m);
    kernel_->cross_point(X_.row(i).transpose(), near_X, k, nullptr);
    for (Eigen::Index a = 0; a < m; ++a) {
      const Eigen::Index j = near[static_cast<std::size_t>(a)];
      if (j != i && k(a) == 0.0) continue;
      rows.push_back(static_cast<int>(j));
      columns.push_back(static_cast<int>(i));
      values.push_back(j == i ? k(a) + diagonal_extra : k(a));
    }
  }
  kernel_nonzeros_ = static_cast<long>(values.size());
  cholmod_triplet* T = cholmod_allocate_triplet(
      static_cast<std::size_t>(n), static_cast<std::size_t>(n), values.size(), -1, CHOLMOD_REAL, c);
  require(T != nullptr, "compact: CHOLMOD could not allocate ", values.size(), " entries");
  std::copy(rows.begin(), rows.end(), static_cast<int*>(T->i));
  std::copy(columns.begin(), columns.end(), static_cast<int*>(T->j));
  std::copy(values.begin(), values.end(), static_cast<double*>(T->x));
  T->nnz = values.size();
  state->K = cholmod_triplet_to_sparse(T, values.size(), c);
  cholmod_free_triplet(&T, c);
  require(state->K != nullptr, "compact: CHOLMOD could not build the sparse kernel matrix");
  state->L = cholmod_analyze(state->K, c);
  if (state->L == nullptr) throw NumericalError("compact: CHOLMOD analysis failed");
  cholmod_factorize(state->K, state->L, c);
  if (c->status == CHOLMOD_NOT_POSDEF || state->L->minor < state->L->n)
    throw NumericalError(detail::concat("compact: K + noise is not positive definite (pivot ",
                                        state->L->minor, " of ", n, ")"));
  require(c->status >= CHOLMOD_OK, "compact: CHOLMOD factorisation failed, status ", c->status);
  // log det K = 2 Σ log L_jj; in a supernode the columns are stored densely (rows × columns).
  const cholmod_factor* L = state->L;
  double log_det = 0;
  const double* x = static_cast<const double*>(L->x);
  if (L->is_super) {
    const int* super = static_cast<const int*>(L->super);
    const int* pi = static_cast<const int*>(L->pi);
    const int* px = static_cast<const int*>(L->px);
    for (std::size_t s = 0; s < L->nsuper; ++s) {
      const int ncols = super[s + 1] - super[s], nrows = pi[s + 1] - pi[s];
      for (int j = 0; j < ncols; ++j) log_det += std::log(x[px[s] + j * nrows + j]);
    }
  } else {
    const int* p = static_cast<const int*>(L->p);
    for (std::size_t j = 0; j < L->n; ++j) log_det += std::log(x[p[j]]);
  }
  log_determinant_ = 2 * log_det;
  cholmod_ = std::move(state);
}

Eigen::MatrixXd CompactGp::solve(const Eigen::Ref<const Eigen::MatrixXd>& B) const {
  ILOSA_DEMAND(cholmod_ && B.rows() == X_.rows());
  cholmod_common* c = &cholmod_->common;
  cholmod_dense* b =
      cholmod_allocate_dense(static_cast<std::size_t>(B.rows()), static_cast<std::size_t>(B.cols()),
                             static_cast<std::size_t>(B.rows()), CHOLMOD_REAL, c);
  Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(b->x), B.rows(), B.cols()) = B;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, cholmod_->L, b, c);
  cholmod_free_dense(&b, c);
  require(x != nullptr, "compact: CHOLMOD solve failed");
  Eigen::MatrixXd out = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(x->x), B.rows(), B.cols());
  cholmod_free_dense(&x, c);
  return out;
}

void CompactGp::predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                              PointPrediction& out) const {
  ILOSA_DEMAND(kernel_ != nullptr && x.size() == X_.cols());
  const Eigen::Index d = X_.cols();
  grid_.query(x, neighbours_);
  const auto s = static_cast<Eigen::Index>(neighbours_.size());
  if (local_X_.rows() < s || local_X_.rows() == 0) {
    // Grows rarely (capacity doubles); the kernel then sees one fixed row count.
    const Eigen::Index capacity = std::max<Eigen::Index>(64, 2 * s);
    local_X_.resize(capacity, d);
    local_K_.resize(capacity, capacity);
    local_dk_.resize(capacity, d);
    local_k_.resize(capacity);
    local_v_.resize(capacity);
  }
  // Rows past s are parked far away, where the kernel and its gradient vanish.
  local_X_.setConstant(kFarAway);
  for (Eigen::Index a = 0; a < s; ++a)
    local_X_.row(a) = X_.row(neighbours_[static_cast<std::size_t>(a)]);
  Eigen::Ref<Eigen::MatrixXd> dk_ref(local_dk_);
  kernel_->cross_point(x, local_X_, local_k_, &dk_ref);
  out.mean.setZero();
  for (Eigen::Index a = 0; a < s; ++a)
    out.mean.noalias() +=
        local_k_(a) * alpha_.row(neighbours_[static_cast<std::size_t>(a)]).transpose();
  // Local variance: K_SS + σ²I + jitter from the stored sparse matrix (its lower triangle).
  const cholmod_sparse* K = cholmod_->K;
  const int* p = static_cast<const int*>(K->p);
  const int* ri = static_cast<const int*>(K->i);
  const double* kx = static_cast<const double*>(K->x);
  for (Eigen::Index b = 0; b < s; ++b) {
    const int col = static_cast<int>(neighbours_[static_cast<std::size_t>(b)]);
    const int* begin = ri + p[col];
    const int* end = ri + p[col + 1];
    for (Eigen::Index a = b; a < s; ++a) {
      const int row = static_cast<int>(neighbours_[static_cast<std::size_t>(a)]);
      const int* hit = std::lower_bound(begin, end, row);
      local_K_(a, b) = (hit != end && *hit == row) ? kx[hit - ri] : 0.0;
    }
  }
  double explained = 0;
  out.variance_gradient.setZero();
  if (s > 0) {
    if (!cholesky_in_place(local_K_.data(), static_cast<int>(s),
                           static_cast<int>(local_K_.outerStride())))
      throw NumericalError("compact: local kernel block not positive definite");
    auto v = local_v_.head(s);
    v = local_k_.head(s);
    const auto Ls = local_K_.topLeftCorner(s, s).triangularView<Eigen::Lower>();
    Ls.solveInPlace(v);
    Ls.transpose().solveInPlace(v);
    explained = local_k_.head(s).dot(v);
    out.variance_gradient.noalias() = -2.0 * local_dk_.topRows(s).transpose() * v;
  }
  out.latent_variance = std::max(0.0, kernel_->prior_variance() - explained);
  out.noisy_variance = out.latent_variance + observation_noise();
}

void CompactGp::predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
                        bool with_variance_gradient) const {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(X_star.cols() == X_.cols(), "predict: test inputs have ", X_star.cols(),
          " columns, the GP was fitted on ", X_.cols());
  const Eigen::Index count = X_star.rows();
  out.mean.resize(count, Y_.cols());
  out.latent_variance.resize(count);
  out.noisy_variance.resize(count);
  out.variance_gradient.resize(with_variance_gradient ? count : 0,
                               with_variance_gradient ? X_.cols() : 0);
  PointPrediction p = make_point_prediction();
  for (Eigen::Index i = 0; i < count; ++i) {
    predict_point(X_star.row(i).transpose(), p);
    out.mean.row(i) = p.mean.transpose();
    out.latent_variance(i) = p.latent_variance;
    out.noisy_variance(i) = p.noisy_variance;
    if (with_variance_gradient) out.variance_gradient.row(i) = p.variance_gradient.transpose();
  }
}

double CompactGp::log_marginal_likelihood() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const double p = static_cast<double>(Y_.cols()), n = static_cast<double>(X_.rows());
  return -0.5 * (Y_.array() * alpha_.array()).sum() - 0.5 * p * log_determinant_ -
         0.5 * n * p * std::log(2.0 * kPi);
}

Eigen::VectorXd CompactGp::log_marginal_likelihood_gradient() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const Eigen::Index n = X_.rows(), d = X_.cols();
  const int num = kernel_->num_hyperparameters(), probes = options_.trace_probes;
  const double p = static_cast<double>(Y_.cols());
  // Rademacher probes z_s and u_s = K⁻¹ z_s.
  std::mt19937_64 rng(options_.seed);
  Eigen::MatrixXd Z(n, probes);
  for (Eigen::Index i = 0; i < Z.size(); ++i) Z.data()[i] = (rng() & 1) ? 1.0 : -1.0;
  const Eigen::MatrixXd U = solve(Z);
  Eigen::VectorXd d_prior, d_noise;
  kernel_diagonal_gradients(*kernel_, X_.row(0), d_prior, d_noise);
  // ½ Σ_ij W_ij ∂K_ij with W = ααᵀ − (P/S) sym(U Zᵀ), over the pairs inside the support.
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(num), part(num);
  std::vector<Eigen::Index> near;
  Eigen::MatrixXd near_X, W;
  const double trace_weight = p / probes;
  double diagonal_sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    grid_.query(X_.row(i).transpose(), near);
    near.erase(std::remove(near.begin(), near.end(), i), near.end());
    diagonal_sum += alpha_.row(i).squaredNorm() - trace_weight * U.row(i).dot(Z.row(i));
    if (near.empty()) continue;
    const auto m = static_cast<Eigen::Index>(near.size());
    near_X.resize(m, d);
    W.resize(1, m);
    for (Eigen::Index a = 0; a < m; ++a) {
      const Eigen::Index j = near[static_cast<std::size_t>(a)];
      near_X.row(a) = X_.row(j);
      W(0, a) = alpha_.row(i).dot(alpha_.row(j)) -
                0.5 * trace_weight * (U.row(i).dot(Z.row(j)) + U.row(j).dot(Z.row(i)));
    }
    kernel_->contract_cross_gradients(X_.row(i), near_X, W, part);
    gradient += 0.5 * part;
  }
  gradient += 0.5 * diagonal_sum * (d_prior + d_noise);
  return gradient;
}

void CompactGp::append(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& y) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require_appendable(x, y, X_.cols(), Y_.cols());
  X_.conservativeResize(X_.rows() + 1, Eigen::NoChange);
  Y_.conservativeResize(Y_.rows() + 1, Eigen::NoChange);
  X_.row(X_.rows() - 1) = x.transpose();
  Y_.row(Y_.rows() - 1) = y.transpose();
  grid_.add(x);
  factorise();  // a new row and column of K: CHOLMOD refactorises (pattern reused by nothing)
  alpha_ = solve(Y_);
}

void CompactGp::add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(dY.rows() == Y_.rows() && dY.cols() == Y_.cols(), "add_to_targets: dY is ", dY.rows(),
          " x ", dY.cols(), ", the targets are ", Y_.rows(), " x ", Y_.cols());
  require(dY.allFinite(), "add_to_targets: dY must be finite");
  Y_ += dY;
  alpha_ += solve(dY);
}

void CompactGp::add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                        const Eigen::Ref<const Eigen::VectorXd>& e) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(w.size() == Y_.rows() && e.size() == Y_.cols(), "add_rank_one_to_targets: w has ",
          w.size(), " entries and e ", e.size(), ", the GP has ", Y_.rows(), " samples and ",
          Y_.cols(), " outputs");
  require(w.allFinite() && e.allFinite(), "add_rank_one_to_targets: w and e must be finite");
  Y_.noalias() += w * e.transpose();
  alpha_.noalias() += solve(w) * e.transpose();
}

void CompactGp::add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(i >= 0 && i < Y_.rows() && dy.size() == Y_.cols(), "add_to_target_row: row ", i, " of ",
          Y_.rows(), " with ", dy.size(), " values for ", Y_.cols(), " outputs");
  require(dy.allFinite(), "add_to_target_row: dy must be finite");
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(Y_.rows());
  unit(i) = 1;
  Y_.row(i) += dy.transpose();
  alpha_.noalias() += solve(unit) * dy.transpose();
}

void CompactGp::mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> out) const {
  ILOSA_DEMAND(kernel_ != nullptr && out.size() == X_.rows());
  std::vector<Eigen::Index> near;
  grid_.query(x, near);
  Eigen::MatrixXd near_X(static_cast<Eigen::Index>(near.size()), X_.cols());
  for (std::size_t a = 0; a < near.size(); ++a)
    near_X.row(static_cast<Eigen::Index>(a)) = X_.row(near[a]);
  Eigen::VectorXd k(near_X.rows());
  kernel_->cross_point(x, near_X, k, nullptr);
  Eigen::VectorXd k_star = Eigen::VectorXd::Zero(X_.rows());
  for (std::size_t a = 0; a < near.size(); ++a) k_star(near[a]) = k(static_cast<Eigen::Index>(a));
  out = solve(k_star);
}

}  // namespace ilosa::gp
