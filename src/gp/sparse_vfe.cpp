#include "gp/sparse_vfe.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <Eigen/Cholesky>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "gp/blas_lapack.hpp"
#include "gp/exact_gp.hpp"
#include "gp/exact_lml.hpp"
#include "gp/row_storage.hpp"
#include "gp/sparse_inducing.hpp"

namespace ilosa::gp {
namespace {

// The data passes split the chunks of X over a fixed number of partial sums ("slots"), chunk c
// into slot c mod S with S = min(kSlots, chunks): each slot adds its chunks in increasing order
// and the slots are added in slot order, whatever thread computed them. The sums therefore do
// not depend on the number of threads (bit for bit, given a single-threaded BLAS).
constexpr Eigen::Index kSlots = 16;

Eigen::Index slot_count(Eigen::Index n, Eigen::Index chunk_rows) {
  return std::min<Eigen::Index>(kSlots,
                                std::max<Eigen::Index>(1, (n + chunk_rows - 1) / chunk_rows));
}

/// Calls body(slot, worker) for every slot, on `threads` workers (the caller is worker 0) taking
/// slots in turn; rethrows the first exception once every worker has stopped.
template <class Body>
void for_each_slot(int threads, Eigen::Index slots, Body&& body) {
  const int workers = static_cast<int>(std::min<Eigen::Index>(std::max(threads, 1), slots));
  if (workers == 1) {
    for (Eigen::Index s = 0; s < slots; ++s) body(s, 0);
    return;
  }
  std::atomic<Eigen::Index> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto run = [&](int worker) {
    try {
      for (Eigen::Index s = next++; s < slots; s = next++) body(s, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = slots;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

/// A full symmetric copy of the matrix whose lower triangle is valid.
Eigen::MatrixXd symmetric_from_lower(const Eigen::MatrixXd& lower) {
  Eigen::MatrixXd full = lower.selfadjointView<Eigen::Lower>();
  return full;
}

}  // namespace

void SparseVfeOptions::validate() const {
  jitter.validate();
  if (inducing_inputs.size() == 0) {
    require(inducing >= 1, "sparse-vfe: inducing must be at least 1, got ", inducing);
    const auto names = inducing_selection_names();
    require(std::find(names.begin(), names.end(), selection) != names.end(),
            "sparse-vfe: unknown selection '", selection, "'; known: greedy-variance, subsample");
  } else {
    require(inducing_inputs.allFinite(), "sparse-vfe: inducing_inputs must be finite");
  }
  require(chunk_rows >= 1, "sparse-vfe: chunk_rows must be at least 1, got ", chunk_rows);
  require(threads >= 1 && threads <= 256, "sparse-vfe: threads must be in [1, 256], got ", threads);
}

SparseVfe::SparseVfe(SparseVfeOptions options) : options_(std::move(options)) {
  options_.validate();
}

SparseVfe::SparseVfe(const SparseVfe&) = default;

std::unique_ptr<Regressor> SparseVfe::clone() const {
  return std::unique_ptr<Regressor>(new SparseVfe(*this));
}

const kernels::Kernel& SparseVfe::kernel() const {
  require(kernel_ != nullptr, "sparse-vfe: used before fit()");
  return *kernel_;
}

void SparseVfe::ensure_capacity(Eigen::Index n) {
  const Eigen::Index capacity = X_.rows();
  if (n <= capacity) return;
  const Eigen::Index grown = grown_capacity(n, capacity);
  grow_rows(X_, grown, n_);
  grow_rows(Y_, grown, n_);
}

void SparseVfe::fit(const kernels::Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& X,
                    const Eigen::Ref<const Eigen::MatrixXd>& Y) {
  validate_training_data(X, Y);
  auto fitted = kernel.clone();
  fitted->bind_input_dimension(static_cast<int>(X.cols()));
  require(fitted->noise_variance() > 0, "sparse-vfe: the kernel '", fitted->to_string(),
          "' has no white noise (noise variance ", fitted->noise_variance(),
          "); a sparse GP needs one (add '+white')");
  if (options_.inducing_inputs.size() > 0) {
    require(options_.inducing_inputs.cols() == X.cols(), "sparse-vfe: inducing_inputs have ",
            options_.inducing_inputs.cols(), " columns, the data ", X.cols());
    Z_ = options_.inducing_inputs;
  } else {
    Z_ = gather_rows(X, select_inducing_indices(options_.selection, *fitted, X, options_.inducing));
  }
  kernel_ = std::move(fitted);
  noise_ = kernel_->noise_variance();
  const Eigen::Index m = Z_.rows();
  Eigen::MatrixXd Kuu;
  kernel_->cross(Z_, Z_, Kuu);
  report_ = factorize_with_jitter(Kuu, options_.jitter, L_);
  L_.triangularView<Eigen::StrictlyUpper>().setZero();

  n_ = 0;
  X_.resize(0, X.cols());
  Y_.resize(0, Y.cols());
  ensure_capacity(X.rows());
  X_.topRows(X.rows()) = X;
  Y_.topRows(Y.rows()) = Y;
  n_ = X.rows();

  // The O(N M²) pass: per chunk K_fu, Aᵀ = K_fu L⁻ᵀ/σ (dtrsm from the right, no transpose),
  // A Aᵀ (dsyrk) and w = A Y/σ, summed per slot (for_each_slot) and then over the slots.
  const double inv_sigma = 1.0 / std::sqrt(noise_);
  const Eigen::Index chunk = options_.chunk_rows, slots = slot_count(n_, chunk);
  std::vector<Eigen::MatrixXd> slot_AAt(static_cast<std::size_t>(slots)),
      slot_w(static_cast<std::size_t>(slots));
  const int workers = static_cast<int>(std::min<Eigen::Index>(options_.threads, slots));
  std::vector<std::unique_ptr<kernels::Kernel>> worker_kernels(static_cast<std::size_t>(workers));
  for (auto& k : worker_kernels) k = kernel_->clone();
  std::vector<Eigen::MatrixXd> worker_Kfu(static_cast<std::size_t>(workers));
  const int mi = static_cast<int>(m);
  for_each_slot(options_.threads, slots, [&](Eigen::Index slot, int worker) {
    const auto& kernel = *worker_kernels[static_cast<std::size_t>(worker)];
    Eigen::MatrixXd& At = worker_Kfu[static_cast<std::size_t>(worker)];
    Eigen::MatrixXd& AAt = slot_AAt[static_cast<std::size_t>(slot)];
    Eigen::MatrixXd& w = slot_w[static_cast<std::size_t>(slot)];
    AAt.setZero(m, m);
    w.setZero(m, Y.cols());
    const double one = 1.0;
    for (Eigen::Index start = slot * chunk; start < n_; start += slots * chunk) {
      const Eigen::Index rows = std::min(chunk, n_ - start);
      const int ri = static_cast<int>(rows);
      kernel.cross(X.middleRows(start, rows), Z_, At);
      dtrsm_("R", "L", "T", "N", &ri, &mi, &inv_sigma, L_.data(), &mi, At.data(), &ri);
      dsyrk_("L", "T", &mi, &ri, &one, At.data(), &ri, &one, AAt.data(), &mi);
      // Each entry of A Y is one contiguous dot product: a lazy product reads Aᵀ once, where a
      // packed product would first copy it.
      w.noalias() += inv_sigma * At.transpose().lazyProduct(Y.middleRows(start, rows));
    }
  });
  AAt_ = slot_AAt[0];
  w_ = slot_w[0];
  for (Eigen::Index s = 1; s < slots; ++s) {
    AAt_ += slot_AAt[static_cast<std::size_t>(s)];
    w_ += slot_w[static_cast<std::size_t>(s)];
  }
  AAt_.triangularView<Eigen::StrictlyUpper>() = AAt_.transpose();
  trace_AAt_ = AAt_.trace();
  y_squared_ = Y.squaredNorm();
  pending_.resize(m, kPendingColumns);
  pending_count_ = 0;
  Eigen::MatrixXd LB = AAt_ + Eigen::MatrixXd::Identity(m, m);
  if (!cholesky_in_place(LB.data(), static_cast<int>(m), static_cast<int>(m)))
    throw NumericalError("sparse-vfe: I + A Aᵀ is not positive definite (non-finite kernel?)");
  LB.triangularView<Eigen::StrictlyUpper>().setZero();
  log_det_B_ = log_determinant_from_cholesky(LB);
  inverse_from_cholesky_in_place(LB.data(), static_cast<int>(m), static_cast<int>(m));
  LB.triangularView<Eigen::StrictlyUpper>() = LB.transpose();
  B_inverse_ = LB;
  k_.resize(m);
  v_.resize(m);
  u_.resize(m);
  beta_step_.resize(Y.cols());
  dk_dx_.resize(m, X.cols());
  update_predictor();
}

void SparseVfe::update_predictor() {
  const Eigen::Index m = Z_.rows();
  update_beta();
  // C = L⁻ᵀ (I − B⁻¹) L⁻¹, symmetric.
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(m, m) - symmetric_from_lower(B_inverse_);
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(T);
  C_ = T.transpose();
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(C_);
  T = 0.5 * (C_ + C_.transpose());
  C_.swap(T);
}

void SparseVfe::update_beta() {
  beta_.noalias() = B_inverse_.selfadjointView<Eigen::Lower>() * w_;
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(beta_);
}

Eigen::MatrixXd SparseVfe::cross_times(const Eigen::Ref<const Eigen::MatrixXd>& R) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(Z_.rows(), R.cols());
  Eigen::MatrixXd Kfu;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    kernel_->cross(X_.middleRows(start, rows), Z_, Kfu);
    out.noalias() += Kfu.transpose() * R.middleRows(start, rows);
  }
  return out;
}

void SparseVfe::predict_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                              PointPrediction& out) const {
  ILOSA_DEMAND(kernel_ != nullptr && x.size() == X_.cols());
  ILOSA_DEMAND(out.mean.size() == Y_.cols() && out.variance_gradient.size() == X_.cols());
  const Eigen::Index m = Z_.rows();
  Eigen::Ref<Eigen::MatrixXd> dk_dx(dk_dx_);
  kernel_->cross_point(x, Z_, k_, &dk_dx);
  out.mean.noalias() = beta_.transpose() * k_;
  symmetric_matrix_vector(C_.data(), static_cast<int>(m), static_cast<int>(m), k_.data(),
                          v_.data());
  out.latent_variance = std::max(0.0, kernel_->prior_variance() - k_.dot(v_));
  out.noisy_variance = out.latent_variance + noise_;
  out.variance_gradient.noalias() = -2.0 * dk_dx_.transpose() * v_;
}

void SparseVfe::predict(const Eigen::Ref<const Eigen::MatrixXd>& X_star, BatchPrediction& out,
                        bool with_variance_gradient) const {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(X_star.cols() == X_.cols(), "predict: test inputs have ", X_star.cols(),
          " columns, the GP was fitted on ", X_.cols());
  const Eigen::Index count = X_star.rows();
  Eigen::MatrixXd K_star;
  kernel_->cross(X_star, Z_, K_star);  // count × M
  out.mean.noalias() = K_star * beta_;
  Eigen::MatrixXd V;
  V.noalias() = K_star * C_.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd explained = (K_star.array() * V.array()).rowwise().sum();
  out.latent_variance = (kernel_->prior_variance() - explained.array()).max(0.0).matrix();
  out.noisy_variance = out.latent_variance.array() + noise_;
  if (!with_variance_gradient) {
    out.variance_gradient.resize(0, 0);
    return;
  }
  out.variance_gradient.resize(count, X_.cols());
  Eigen::VectorXd k(Z_.rows());
  Eigen::MatrixXd dk_dx(Z_.rows(), X_.cols());
  Eigen::Ref<Eigen::MatrixXd> dk_ref(dk_dx);
  for (Eigen::Index i = 0; i < count; ++i) {
    kernel_->cross_point(X_star.row(i).transpose(), Z_, k, &dk_ref);
    out.variance_gradient.row(i).noalias() = -2.0 * (dk_dx.transpose() * V.row(i).transpose());
  }
}

double SparseVfe::log_marginal_likelihood() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const double n = static_cast<double>(n_), p = static_cast<double>(Y_.cols());
  const Eigen::MatrixXd Bw = B_inverse_.selfadjointView<Eigen::Lower>() * w_;
  const double explained = (w_.array() * Bw.array()).sum();
  return -0.5 * n * p * std::log(2.0 * kPi * noise_) - 0.5 * p * log_det_B_ -
         0.5 * y_squared_ / noise_ + 0.5 * explained -
         0.5 * p / noise_ * (n * kernel_->prior_variance() - noise_ * trace_AAt_);
}

SparseVfe::GradientWeights SparseVfe::gradient_weights() const {
  const double p = static_cast<double>(Y_.cols());
  GradientWeights g;
  // K_uf α = K_uf Y/σ² − K_uf K_fu β/σ² = L (w − AAᵀ Lᵀβ) and Lᵀβ = B⁻¹w, so
  // K_uu⁻¹ K_uf α = L⁻ᵀ (w − (B − I) B⁻¹ w) = L⁻ᵀ B⁻¹ w = β: no pass over the data.
  g.V_alpha = beta_;
  // W_uu = −½ (Vα)(Vα)ᵀ + (P/2)(C − L⁻ᵀ A Aᵀ L⁻¹).
  Eigen::MatrixXd whitened = AAt_;
  if (pending_count_ > 0)
    symmetric_rank_update(pending_.leftCols(pending_count_), whitened);  // appended columns
  whitened = symmetric_from_lower(whitened);
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(whitened);
  Eigen::MatrixXd VVt = whitened.transpose();
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(VVt);
  g.C = symmetric_from_lower(C_);
  g.W_uu = 0.5 * p * (g.C - 0.5 * (VVt + VVt.transpose()));
  g.W_uu.noalias() -= 0.5 * g.V_alpha * g.V_alpha.transpose();
  return g;
}

void SparseVfe::cross_weights(const GradientWeights& g, Eigen::Index start, Eigen::Index rows,
                              const Eigen::MatrixXd& Kfu, Eigen::MatrixXd& alpha,
                              Eigen::MatrixXd& W_uf) const {
  const double p = static_cast<double>(Y_.cols());
  // α = (Y − K_fu β)/σ² and W_uf = β αᵀ + (P/σ²) C K_uf: the one O(M² · rows) product of the
  // gradient goes through BLAS dgemm.
  alpha = Y_.middleRows(start, rows);
  // K_fu β column by column of K_fu (P ≪ M): no packed copy of the rows × M block.
  for (Eigen::Index j = 0; j < Kfu.cols(); ++j) alpha.noalias() -= Kfu.col(j) * beta_.row(j);
  alpha /= noise_;
  W_uf.resize(Z_.rows(), rows);
  W_uf.noalias() = g.V_alpha * alpha.transpose();
  multiply_transposed(p / noise_, g.C, Kfu, 1.0, W_uf);
}

Eigen::VectorXd SparseVfe::log_marginal_likelihood_gradient() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const Eigen::Index m = Z_.rows(), num = kernel_->num_hyperparameters();
  const double n = static_cast<double>(n_), p = static_cast<double>(Y_.cols());
  Eigen::VectorXd d_prior, d_noise;
  kernel_diagonal_gradients(*kernel_, Z_.row(0), d_prior, d_noise);
  const GradientWeights g = gradient_weights();

  // The gram contraction of W_uu also carries tr(W_uu) ∂σ², which K_uu (a cross matrix) does
  // not have.
  Eigen::VectorXd gradient(num);
  kernel_->contract_gram_gradients(Z_, g.W_uu, gradient);
  gradient -= g.W_uu.trace() * d_noise;

  // W_uf is contracted chunk by chunk with ∂K_uf (one pass over the M·b pairs of each chunk),
  // the chunks summed per slot and the slots in order, as in fit().
  const Eigen::Index chunk = options_.chunk_rows, slots = slot_count(n_, chunk);
  const int workers = static_cast<int>(std::min<Eigen::Index>(options_.threads, slots));
  std::vector<std::unique_ptr<kernels::Kernel>> worker_kernels(static_cast<std::size_t>(workers));
  for (auto& k : worker_kernels) k = kernel_->clone();
  struct Scratch {
    Eigen::MatrixXd Kfu, alpha, W_uf;
    Eigen::VectorXd part;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(workers));
  std::vector<Eigen::VectorXd> slot_gradient(static_cast<std::size_t>(slots));
  std::vector<double> slot_alpha_squared(static_cast<std::size_t>(slots), 0.0);
  for_each_slot(options_.threads, slots, [&](Eigen::Index slot, int worker) {
    const auto& kernel = *worker_kernels[static_cast<std::size_t>(worker)];
    Scratch& w = scratch[static_cast<std::size_t>(worker)];
    Eigen::VectorXd& sum = slot_gradient[static_cast<std::size_t>(slot)];
    double& alpha_squared = slot_alpha_squared[static_cast<std::size_t>(slot)];
    sum.setZero(num);
    w.part.resize(num);
    for (Eigen::Index start = slot * chunk; start < n_; start += slots * chunk) {
      const Eigen::Index rows = std::min(chunk, n_ - start);
      kernel.cross(X_.middleRows(start, rows), Z_, w.Kfu);
      cross_weights(g, start, rows, w.Kfu, w.alpha, w.W_uf);
      alpha_squared += w.alpha.squaredNorm();
      kernel.contract_cross_gradients(Z_, X_.middleRows(start, rows), w.W_uf, w.part);
      sum += w.part;
    }
  });
  double alpha_squared = 0;
  for (Eigen::Index s = 0; s < slots; ++s) {
    gradient += slot_gradient[static_cast<std::size_t>(s)];
    alpha_squared += slot_alpha_squared[static_cast<std::size_t>(s)];
  }

  const double trace_T = static_cast<double>(m) - B_inverse_.trace();
  const double trace_R = alpha_squared - p * (n - trace_T) / noise_;
  const double residual_trace = n * kernel_->prior_variance() - noise_ * trace_AAt_;
  const double noise_coefficient = 0.5 * trace_R + 0.5 * p * residual_trace / (noise_ * noise_);
  gradient += noise_coefficient * d_noise - 0.5 * p * n / noise_ * d_prior;
  return gradient;
}

Eigen::MatrixXd SparseVfe::inducing_inputs_gradient() const {
  ILOSA_DEMAND(kernel_ != nullptr);
  const Eigen::Index m = Z_.rows(), d = Z_.cols();
  const GradientWeights g = gradient_weights();
  // ∂F/∂z_u = Σ_f W_uf[u, f] ∂k(z_u, x_f)/∂z_u + 2 Σ_v W_uu[u, v] ∂k(z_u, z_v)/∂z_u (W_uu is
  // symmetric; the v = u term vanishes for a stationary kernel).
  Eigen::MatrixXd gradient(m, d);
  Eigen::VectorXd k(m);
  Eigen::MatrixXd dk(m, d);
  for (Eigen::Index u = 0; u < m; ++u) {
    Eigen::Ref<Eigen::MatrixXd> dk_ref(dk);
    kernel_->cross_point(Z_.row(u).transpose(), Z_, k, &dk_ref);
    gradient.row(u).noalias() = 2.0 * g.W_uu.row(u) * dk;
  }
  Eigen::MatrixXd Kfu, alpha, W_uf, dk_f;
  Eigen::VectorXd k_f;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    kernel_->cross(X_.middleRows(start, rows), Z_, Kfu);
    cross_weights(g, start, rows, Kfu, alpha, W_uf);
    k_f.resize(rows);
    dk_f.resize(rows, d);
    Eigen::Ref<Eigen::MatrixXd> dk_ref(dk_f);
    for (Eigen::Index u = 0; u < m; ++u) {
      kernel_->cross_point(Z_.row(u).transpose(), X_.middleRows(start, rows), k_f, &dk_ref);
      gradient.row(u).noalias() += W_uf.row(u) * dk_f;
    }
  }
  return gradient;
}

void SparseVfe::append(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& y) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require_appendable(x, y, X_.cols(), Y_.cols());
  ensure_capacity(n_ + 1);
  X_.row(n_) = x.transpose();
  Y_.row(n_) = y.transpose();
  ++n_;
  // O(M²) and allocation-free: only the lower triangles of B⁻¹ and C are kept, read by
  // dsymv/dtrsv and updated in one sweep over their columns (the rank-one updates fused), so
  // that each M × M triangle is streamed once.
  const double inv_sigma = 1.0 / std::sqrt(noise_);
  const int m = static_cast<int>(Z_.rows()), one_step = 1;
  const double one = 1.0, zero = 0.0;
  // a = L⁻¹ k_u / σ is the new column of A.
  kernel_->cross_point(x, Z_, k_, nullptr);
  k_ *= inv_sigma;
  dtrsv_("L", "N", "N", &m, L_.data(), &m, k_.data(), &one_step);
  const auto& a = k_;
  trace_AAt_ += a.squaredNorm();
  // Sherman–Morrison: (B + a aᵀ)⁻¹ = B⁻¹ − u uᵀ / s, u = B⁻¹ a, s = 1 + aᵀ u ≥ 1.
  dsymv_("L", &m, &one, B_inverse_.data(), &m, a.data(), &one_step, &zero, u_.data(), &one_step);
  const double s = 1.0 + a.dot(u_), inv_s = 1.0 / s;
  // With w' = w + a yᵀ/σ and B'⁻¹a = u/s: B'⁻¹w' = B⁻¹w + (u/s)(yᵀ/σ − uᵀw), so β = L⁻ᵀB⁻¹w
  // changes by g (yᵀ/σ − uᵀw)/s with g = L⁻ᵀ u.
  beta_step_.noalias() = u_.transpose() * w_;
  beta_step_ = (inv_sigma * y.transpose() - beta_step_) * inv_s;
  w_.noalias() += a * (inv_sigma * y.transpose());
  y_squared_ += y.squaredNorm();
  log_det_B_ += std::log(s);
  auto& g = v_;
  g = u_;
  dtrsv_("L", "T", "N", &m, L_.data(), &m, g.data(), &one_step);
  // A Aᵀ += a aᵀ is only needed by the gradient: the columns wait in pending_ and are added
  // kPendingColumns at a time by one dsyrk.
  pending_.col(pending_count_++) = a;
  if (pending_count_ == kPendingColumns) {
    symmetric_rank_update(pending_, AAt_);
    pending_count_ = 0;
  }
  // B⁻¹ −= u uᵀ/s, C = L⁻ᵀ (I − B⁻¹) L⁻¹ += g gᵀ/s (lower triangles).
  for (Eigen::Index j = 0; j < m; ++j) {
    const Eigen::Index below = m - j;
    B_inverse_.col(j).tail(below) -= (inv_s * u_(j)) * u_.tail(below);
    C_.col(j).tail(below) += (inv_s * g(j)) * g.tail(below);
  }
  beta_.noalias() += g * beta_step_;
}

void SparseVfe::add_to_targets(const Eigen::Ref<const Eigen::MatrixXd>& dY) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(dY.rows() == n_ && dY.cols() == Y_.cols(), "add_to_targets: dY is ", dY.rows(), " x ",
          dY.cols(), ", the targets are ", n_, " x ", Y_.cols());
  require(dY.allFinite(), "add_to_targets: dY must be finite");
  // w = L⁻¹ K_uf Y / σ² is linear in Y.
  Eigen::MatrixXd dw = cross_times(dY) / noise_;
  L_.triangularView<Eigen::Lower>().solveInPlace(dw);
  w_ += dw;
  Y_.topRows(n_) += dY;
  y_squared_ = Y_.topRows(n_).squaredNorm();
  update_beta();
}

void SparseVfe::add_rank_one_to_targets(const Eigen::Ref<const Eigen::VectorXd>& w,
                                        const Eigen::Ref<const Eigen::VectorXd>& e) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(w.size() == n_ && e.size() == Y_.cols(), "add_rank_one_to_targets: w has ", w.size(),
          " entries and e ", e.size(), ", the GP has ", n_, " samples and ", Y_.cols(), " outputs");
  require(w.allFinite() && e.allFinite(), "add_rank_one_to_targets: w and e must be finite");
  Eigen::MatrixXd g = cross_times(w) / noise_;
  L_.triangularView<Eigen::Lower>().solveInPlace(g);
  w_.noalias() += g * e.transpose();
  Y_.topRows(n_).noalias() += w * e.transpose();
  y_squared_ = Y_.topRows(n_).squaredNorm();
  update_beta();
}

void SparseVfe::add_to_target_row(Eigen::Index i, const Eigen::Ref<const Eigen::VectorXd>& dy) {
  ILOSA_DEMAND(kernel_ != nullptr);
  require(i >= 0 && i < n_ && dy.size() == Y_.cols(), "add_to_target_row: row ", i, " of ", n_,
          " with ", dy.size(), " values for ", Y_.cols(), " outputs");
  require(dy.allFinite(), "add_to_target_row: dy must be finite");
  kernel_->cross_point(X_.row(i).transpose(), Z_, u_, nullptr);
  L_.triangularView<Eigen::Lower>().solveInPlace(u_);
  w_.noalias() += u_ * dy.transpose() / noise_;
  y_squared_ -= Y_.row(i).squaredNorm();
  Y_.row(i) += dy.transpose();
  y_squared_ += Y_.row(i).squaredNorm();
  update_beta();
}

void SparseVfe::mean_weights(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> out) const {
  ILOSA_DEMAND(kernel_ != nullptr && out.size() == n_);
  Eigen::VectorXd t(Z_.rows());
  kernel_->cross_point(x, Z_, t, nullptr);
  L_.triangularView<Eigen::Lower>().solveInPlace(t);
  t = (B_inverse_.selfadjointView<Eigen::Lower>() * t).eval();
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(t);
  t /= noise_;
  Eigen::MatrixXd Kfu;
  for (Eigen::Index start = 0; start < n_; start += options_.chunk_rows) {
    const Eigen::Index rows = std::min(options_.chunk_rows, n_ - start);
    kernel_->cross(X_.middleRows(start, rows), Z_, Kfu);
    out.segment(start, rows).noalias() = Kfu * t;
  }
}

}  // namespace ilosa::gp
