#include "kernels/distance_kernel.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace ilosa::kernels {
namespace {

// Below this many rows in A, the column-by-column contraction loops over B's rows instead.
constexpr Eigen::Index kFewRows = 32;

}  // namespace

DistanceKernel::DistanceKernel(std::string name, bool ard, const ParameterSetting& length_scale)
    : name_(std::move(name)),
      ard_(ard),
      length_scale_lower_(length_scale.lower),
      length_scale_upper_(length_scale.upper) {
  require(!length_scale.values.empty(), "kernel '", name_, "': length_scale needs a value");
  require(ard_ || length_scale.values.size() == 1, "kernel '", name_,
          "': an isotropic kernel takes one length_scale, got ", length_scale.values.size(),
          " (use '", name_, "(ard, ...)' for one per dimension)");
  require(length_scale.lower > 0 && length_scale.upper > length_scale.lower, "kernel '", name_,
          "': length_scale bounds must satisfy 0 < lower < upper, got [", length_scale.lower, ", ",
          length_scale.upper, "]");
  length_scale_.resize(static_cast<Eigen::Index>(length_scale.values.size()));
  for (std::size_t i = 0; i < length_scale.values.size(); ++i) {
    const double l = length_scale.values[i];
    require(std::isfinite(l) && l > 0, "kernel '", name_, "': length_scale must be > 0, got ", l);
    require(within_bounds(l, length_scale.lower, length_scale.upper), "kernel '", name_,
            "': length_scale ", l, " is outside its bounds [", length_scale.lower, ", ",
            length_scale.upper, "]");
    length_scale_(static_cast<Eigen::Index>(i)) =
        onto_bounds(l, length_scale.lower, length_scale.upper);
  }
  if (ard_ && length_scale_.size() > 1) dimension_ = static_cast<int>(length_scale_.size());
}

void DistanceKernel::copy_state_to(DistanceKernel& other) const {
  other.dimension_ = dimension_;
  other.length_scale_ = length_scale_;
}

void DistanceKernel::bind_input_dimension(int dimension) {
  require(dimension > 0, "kernel '", name_, "': input dimension must be > 0, got ", dimension);
  if (ard_) {
    if (length_scale_.size() == 1 && dimension_ == 0) {
      length_scale_ = Eigen::VectorXd::Constant(dimension, length_scale_(0));
    }
    require(length_scale_.size() == dimension, "kernel '", name_, "(ard)' has ",
            length_scale_.size(), " length scales but the inputs have ", dimension, " dimensions");
  } else {
    require(dimension_ == 0 || dimension_ == dimension, "kernel '", name_, "' is bound to ",
            dimension_, " input dimensions, got ", dimension);
  }
  dimension_ = dimension;
}

int DistanceKernel::num_hyperparameters() const {
  return num_length_scales() + static_cast<int>(shape_parameters().size());
}

std::vector<Hyperparameter> DistanceKernel::hyperparameters() const {
  std::vector<Hyperparameter> out;
  for (int i = 0; i < num_length_scales(); ++i) {
    std::string param_name = name_ + ".length_scale";
    if (ard_) param_name += "[" + std::to_string(i) + "]";
    out.push_back({param_name, length_scale_(i), length_scale_lower_, length_scale_upper_});
  }
  for (auto& shape : shape_parameters()) out.push_back(shape);
  return out;
}

void check_new_bounds(const std::string& group, double lower, double upper) {
  require(lower > 0 && upper > lower && std::isfinite(upper), "bounds of '", group,
          "' must satisfy 0 < lower < upper < inf, got [", lower, ", ", upper, "]");
}

int DistanceKernel::set_bounds(const std::string& group, double lower, double upper) {
  if (group != name_ + ".length_scale") return set_shape_bounds(group, lower, upper);
  check_new_bounds(group, lower, upper);
  length_scale_lower_ = lower;
  length_scale_upper_ = upper;
  length_scale_ = length_scale_.cwiseMax(lower).cwiseMin(upper);
  return num_length_scales();
}

void DistanceKernel::assign_log_hyperparameters(const double* log_theta) {
  for (int i = 0; i < num_length_scales(); ++i) length_scale_(i) = std::exp(log_theta[i]);
  assign_log_shape_parameters(log_theta + num_length_scales());
}

std::string DistanceKernel::to_string() const {
  std::string out = name_ + "(" + (ard_ ? "ard" : "iso") + ",length_scale=";
  if (ard_) {
    out += "[";
    for (int i = 0; i < num_length_scales(); ++i) {
      out += (i ? "," : "") + format_number(length_scale_(i));
    }
    out += "]";
  } else {
    out += format_number(length_scale_(0));
  }
  out += ",bounds=[" + format_number(length_scale_lower_) + "," +
         format_number(length_scale_upper_) + "]" + shape_spec() + ")";
  return out;
}

void DistanceKernel::check_dimension(Eigen::Index columns, const char* what) const {
  require(dimension_ == 0 || columns == dimension_, "kernel '", name_, "': ", what, " has ",
          columns, " columns, the kernel is bound to ", dimension_, " input dimensions");
  require(ard_ || dimension_ != 0 || columns > 0, "kernel '", name_, "': ", what,
          " has no columns");
  require(!ard_ || length_scale_.size() == columns, "kernel '", name_, "(ard)': ", what, " has ",
          columns, " columns but the kernel has ", length_scale_.size(), " length scales");
}

void DistanceKernel::squared_distances(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                       const Eigen::Ref<const Eigen::MatrixXd>& B,
                                       Eigen::MatrixXd& r2) const {
  const Eigen::Index dims = A.cols();
  if (dims == 0) {
    r2.setZero(A.rows(), B.rows());
    return;
  }
  r2.resize(A.rows(), B.rows());
  // A scaled once; then each column of r2 (one row of B) is formed in one pass while it is in
  // cache. Differences, not |a|² + |b|² − 2ab: no cancellation for nearby points.
  Eigen::ArrayXd inv_l(dims);
  Eigen::ArrayXXd a(A.rows(), dims);
  for (Eigen::Index d = 0; d < dims; ++d) {
    inv_l(d) = 1.0 / length_scale_(ard_ ? d : 0);
    a.col(d) = A.col(d).array() * inv_l(d);
  }
  for (Eigen::Index j = 0; j < B.rows(); ++j) {
    auto column = r2.col(j).array();
    column = (a.col(0) - B(j, 0) * inv_l(0)).square();
    for (Eigen::Index d = 1; d < dims; ++d) column += (a.col(d) - B(j, d) * inv_l(d)).square();
  }
}

void DistanceKernel::gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const {
  cross(X, X, K);
}

void DistanceKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                           const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
  check_dimension(A.cols(), "the first input matrix");
  check_dimension(B.cols(), "the second input matrix");
  squared_distances(A, B, K);
  Eigen::Map<Eigen::ArrayXd> flat(K.data(), K.size());
  profile(flat, flat, nullptr);
}

void DistanceKernel::pair_profile(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& r2,
                                  Eigen::MatrixXd& k, Eigen::MatrixXd& dk_dr2) const {
  check_dimension(A.cols(), "the first input matrix");
  check_dimension(B.cols(), "the second input matrix");
  squared_distances(A, B, r2);
  k.resize(A.rows(), B.rows());
  dk_dr2.resize(A.rows(), B.rows());
  Eigen::Map<const Eigen::ArrayXd> r2_flat(r2.data(), r2.size());
  Eigen::Map<Eigen::ArrayXd> k_flat(k.data(), k.size());
  Eigen::Map<Eigen::ArrayXd> dk_flat(dk_dr2.data(), dk_dr2.size());
  Eigen::Ref<Eigen::ArrayXd> dk_ref(dk_flat);
  profile(r2_flat, k_flat, &dk_ref);
}

void DistanceKernel::gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                    std::vector<Eigen::MatrixXd>& dK) const {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd r2, k, dk_dr2;
  pair_profile(X, X, r2, k, dk_dr2);
  dK.resize(static_cast<std::size_t>(num_hyperparameters()));
  if (ard_) {
    for (Eigen::Index d = 0; d < X.cols(); ++d) {
      const double inv_l = 1.0 / length_scale_(d);
      const Eigen::ArrayXd x = X.col(d).array() * inv_l;
      auto& out = dK[static_cast<std::size_t>(d)];
      out.resize(n, n);
      for (Eigen::Index j = 0; j < n; ++j) {
        out.col(j).array() = -2.0 * dk_dr2.col(j).array() * (x - x(j)).square();
      }
    }
  } else {
    dK[0] = (-2.0 * dk_dr2.array() * r2.array()).matrix();
  }
  Eigen::Map<const Eigen::ArrayXd> r2_flat(r2.data(), r2.size());
  Eigen::Map<const Eigen::ArrayXd> k_flat(k.data(), k.size());
  const int shapes = static_cast<int>(shape_parameters().size());
  for (int s = 0; s < shapes; ++s) {
    auto& out = dK[static_cast<std::size_t>(num_length_scales() + s)];
    out.resize(n, n);
    Eigen::Map<Eigen::ArrayXd> out_flat(out.data(), out.size());
    shape_gradient(s, r2_flat, k_flat, out_flat);
  }
}

void DistanceKernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                             const Eigen::Ref<const Eigen::MatrixXd>& W,
                                             Eigen::Ref<Eigen::VectorXd> out) const {
  Eigen::MatrixXd r2, k, dk_dr2;
  pair_profile(X, X, r2, k, dk_dr2);
  contract_pairs(X, X, W, r2, k, dk_dr2, out);
}

void DistanceKernel::contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                              const Eigen::Ref<const Eigen::MatrixXd>& B,
                                              const Eigen::Ref<const Eigen::MatrixXd>& W,
                                              Eigen::Ref<Eigen::VectorXd> out) const {
  contract_cross_gradients_and_sum(A, B, W, out);
}

double DistanceKernel::contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                        const Eigen::Ref<const Eigen::MatrixXd>& B,
                                                        const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                        Eigen::Ref<Eigen::VectorXd> out) const {
  check_dimension(A.cols(), "the first input matrix");
  check_dimension(B.cols(), "the second input matrix");
  ILOSA_DEMAND(W.rows() == A.rows() && W.cols() == B.rows() && A.cols() == B.cols() &&
               out.size() == num_hyperparameters());
  if (A.rows() < kFewRows && A.rows() < B.rows()) {
    // Few rows in A (the compact GP contracts one sample against its neighbours): loop over the
    // longer side instead, K(A, B) = K(B, A)ᵀ; the squared differences are the same numbers.
    const Eigen::MatrixXd W_transposed = W.transpose();
    return contract_cross_gradients_and_sum(B, A, W_transposed, out);
  }
  const Eigen::Index m = A.rows(), dims = A.cols();
  // One column of W (one row b of B against all of A) at a time: every buffer is |A| long and
  // stays in cache, and r², f and f' are formed once per pair as in pair_profile (same order of
  // operations, so the same values).
  scratch_scaled_a_.resize(m, dims);
  scratch_squares_.resize(m, dims);
  scratch_col_r2_.resize(m);
  scratch_col_k_.resize(m);
  scratch_col_dk_.resize(m);
  const int shapes = static_cast<int>(shape_parameters().size());
  if (shapes > 0) scratch_col_shape_.resize(m);
  Eigen::VectorXd inv_l(dims);
  for (Eigen::Index d = 0; d < dims; ++d) {
    inv_l(d) = 1.0 / length_scale_(ard_ ? d : 0);
    scratch_scaled_a_.col(d) = A.col(d).array() * inv_l(d);
  }
  Eigen::Ref<Eigen::ArrayXd> dk_ref(scratch_col_dk_);
  out.setZero();
  double total = 0;
  for (Eigen::Index j = 0; j < B.rows(); ++j) {
    scratch_col_r2_.setZero();
    for (Eigen::Index d = 0; d < dims; ++d) {
      scratch_squares_.col(d) = (scratch_scaled_a_.col(d) - B(j, d) * inv_l(d)).square();
      scratch_col_r2_ += scratch_squares_.col(d);
    }
    profile(scratch_col_r2_, scratch_col_k_, &dk_ref);
    const auto w = W.col(j).array();
    total += (w * scratch_col_k_).sum();
    // ∂K/∂ log ℓ_d = −2 f'(r²) Δ_d²/ℓ_d²: fold W ∘ f' once, then one pass per dimension.
    scratch_col_dk_ *= -2.0 * w;
    if (ard_) {
      for (Eigen::Index d = 0; d < dims; ++d) {
        out(d) += (scratch_col_dk_ * scratch_squares_.col(d)).sum();
      }
    } else {
      out(0) += (scratch_col_dk_ * scratch_col_r2_).sum();
    }
    for (int s = 0; s < shapes; ++s) {
      shape_gradient(s, scratch_col_r2_, scratch_col_k_, scratch_col_shape_);
      out(num_length_scales() + s) += (w * scratch_col_shape_).sum();
    }
  }
  return total;
}

void DistanceKernel::contract_pairs(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                    const Eigen::Ref<const Eigen::MatrixXd>& B,
                                    const Eigen::Ref<const Eigen::MatrixXd>& W,
                                    const Eigen::MatrixXd& r2, const Eigen::MatrixXd& k,
                                    Eigen::MatrixXd& dk_dr2,
                                    Eigen::Ref<Eigen::VectorXd> out) const {
  // ∂K/∂ log ℓ_d = −2 f'(r²) Δ_d²/ℓ_d²: fold W ∘ f' once, then one pass per dimension.
  dk_dr2.array() *= -2.0 * W.array();
  if (ard_) {
    for (Eigen::Index d = 0; d < A.cols(); ++d) {
      const double inv_l = 1.0 / length_scale_(d);
      const Eigen::ArrayXd a = A.col(d).array() * inv_l;
      const Eigen::ArrayXd b = B.col(d).array() * inv_l;
      double sum = 0;
      for (Eigen::Index j = 0; j < B.rows(); ++j)
        sum += (dk_dr2.col(j).array() * (a - b(j)).square()).sum();
      out(d) = sum;
    }
  } else {
    out(0) = (dk_dr2.array() * r2.array()).sum();
  }
  const int shapes = static_cast<int>(shape_parameters().size());
  if (shapes == 0) return;
  Eigen::Map<const Eigen::ArrayXd> r2_flat(r2.data(), r2.size());
  Eigen::Map<const Eigen::ArrayXd> k_flat(k.data(), k.size());
  Eigen::ArrayXd gradient(r2.size());
  const Eigen::MatrixXd W_dense = W;  // contiguous, in the layout of r2
  for (int s = 0; s < shapes; ++s) {
    shape_gradient(s, r2_flat, k_flat, gradient);
    out(num_length_scales() + s) =
        (Eigen::Map<const Eigen::ArrayXd>(W_dense.data(), W_dense.size()) * gradient).sum();
  }
}

void DistanceKernel::cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                                 const Eigen::Ref<const Eigen::MatrixXd>& X,
                                 Eigen::Ref<Eigen::VectorXd> k,
                                 Eigen::Ref<Eigen::MatrixXd>* dk_dx) const {
  const Eigen::Index n = X.rows();
  ILOSA_DEMAND(x.size() == X.cols() && k.size() == n);
  if (scratch_r2_.size() != n) {
    scratch_r2_.resize(n);
    scratch_dk_.resize(n);
  }
  scratch_r2_.setZero();
  for (Eigen::Index d = 0; d < X.cols(); ++d) {
    const double inv_l = 1.0 / length_scale_(ard_ ? d : 0);
    scratch_r2_ += ((X.col(d).array() - x(d)) * inv_l).square();
  }
  if (dk_dx == nullptr) {
    profile(scratch_r2_, k.array(), nullptr);
    return;
  }
  ILOSA_DEMAND(dk_dx->rows() == n && dk_dx->cols() == X.cols());
  Eigen::Ref<Eigen::ArrayXd> dk_ref(scratch_dk_);
  profile(scratch_r2_, k.array(), &dk_ref);
  for (Eigen::Index d = 0; d < X.cols(); ++d) {
    const double l = length_scale_(ard_ ? d : 0);
    dk_dx->col(d).array() = scratch_dk_ * (x(d) - X.col(d).array()) * (2.0 / (l * l));
  }
}

void DistanceKernel::append_length_scales(std::vector<double>& out) const {
  out.insert(out.end(), length_scale_.data(), length_scale_.data() + length_scale_.size());
}

bool DistanceKernel::describe_scaled_distance(ScaledDistanceForm& part) const {
  if (has_shape_parameters()) return false;  // the fused objective has no ∂f/∂ shape
  part = ScaledDistanceForm{};
  part.profile = this;
  part.length_scale_index = 0;
  return true;
}

}  // namespace ilosa::kernels
