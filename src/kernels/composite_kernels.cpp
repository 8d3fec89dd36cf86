#include "kernels/composite_kernels.hpp"

#include <map>

#include "common/errors.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace ilosa::kernels {
namespace {

// Fast paths of the cross-covariance methods. They rest on one fact of the kernel contract:
// K(A, B) of const, white and of any sum or product of those is one number s for every pair
// (white contributes 0: distinct samples never share noise; Kernel::constant_cross), so such an
// operand needs no matrix, and its contraction is Σ W ∘ ∂s = ∂s · Σ W.

bool has_constant_cross(const Kernel& kernel) { return kernel.constant_cross(nullptr, nullptr); }

/// That number s (has_constant_cross(kernel) must hold).
double constant_cross_value(const Kernel& kernel) {
  double s = 0;
  kernel.constant_cross(&s, nullptr);
  return s;
}

/// The operands' numbers s_a and s_b and, if `gradient` is not null, their ∂s into its head and
/// tail (a composite's hyper-parameters are the left operand's, then the right's); false unless
/// both operands are constant between samples.
bool operands_constant_cross(const Kernel& left, const Kernel& right, double& left_value,
                             double& right_value, Eigen::Ref<Eigen::VectorXd>* gradient) {
  if (!has_constant_cross(left) || !has_constant_cross(right)) return false;
  if (!gradient) {
    left.constant_cross(&left_value, nullptr);
    right.constant_cross(&right_value, nullptr);
    return true;
  }
  Eigen::Ref<Eigen::VectorXd> left_gradient = gradient->head(left.num_hyperparameters());
  Eigen::Ref<Eigen::VectorXd> right_gradient = gradient->tail(right.num_hyperparameters());
  left.constant_cross(&left_value, &left_gradient);
  right.constant_cross(&right_value, &right_gradient);
  return true;
}

/// kernel.contract_cross_gradients(A, B, W, out), returning Σ W ∘ K(A, B) as well: the weight
/// of a constant factor when `kernel` is the other factor of a product. The distance kernels
/// get it from their contraction pass, so a product with a constant visits each pair once.
double contract_and_sum(const Kernel& kernel, const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::MatrixXd>& B,
                        const Eigen::Ref<const Eigen::MatrixXd>& W,
                        Eigen::Ref<Eigen::VectorXd> out) {
  double s = 0;
  if (kernel.constant_cross(&s, &out)) {
    if (s == 0.0 && out.isZero(0.0)) return 0.0;  // white: nothing depends on W
    const double weight = W.sum();
    out *= weight;
    return s * weight;
  }
  return kernel.contract_cross_gradients_and_sum(A, B, W, out);
}

/// The constant operand's s, and ∂s into `out` (has_constant_cross must hold).
double constant_cross_and_gradient(const Kernel& constant, Eigen::Ref<Eigen::VectorXd> out) {
  double s = 0;
  constant.constant_cross(&s, &out);
  return s;
}

double contract_product_and_sum(const ProductKernel& product,
                                const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Ref<Eigen::VectorXd> out) {
  const Kernel& left = product.left();
  const Kernel& right = product.right();
  const int n_left = left.num_hyperparameters(), n_right = right.num_hyperparameters();
  const bool right_constant = has_constant_cross(right);
  if (right_constant || has_constant_cross(left)) {
    // K = s K_o: Σ W ∘ ∂K/∂θ_o = s Σ W ∘ ∂K_o/∂θ_o, Σ W ∘ ∂K/∂θ_s = ∂s Σ W ∘ K_o, and
    // Σ W ∘ K_o comes with the other operand's contraction: one pass over the pairs.
    const Kernel& constant = right_constant ? right : left;
    const Kernel& other = right_constant ? left : right;
    Eigen::Ref<Eigen::VectorXd> out_constant =
        right_constant ? out.tail(n_right) : out.head(n_left);
    Eigen::Ref<Eigen::VectorXd> out_other = right_constant ? out.head(n_left) : out.tail(n_right);
    const double weight = contract_and_sum(other, A, B, W, out_other);
    const double s = constant_cross_and_gradient(constant, out_constant);
    out_other *= s;
    out_constant *= weight;
    return s * weight;
  }
  // General case: each side contracts against W weighted by the other side's cross matrix.
  Eigen::MatrixXd weighted;
  right.cross(A, B, weighted);
  weighted.array() *= W.array();
  const double total = contract_and_sum(left, A, B, weighted, out.head(n_left));
  left.cross(A, B, weighted);
  weighted.array() *= W.array();
  right.contract_cross_gradients(A, B, weighted, out.tail(n_right));
  return total;
}

}  // namespace

CompositeKernel::CompositeKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right)
    : left_(std::move(left)), right_(std::move(right)) {
  ILOSA_DEMAND(left_ && right_);
}

void CompositeKernel::bind_input_dimension(int dimension) {
  left_->bind_input_dimension(dimension);
  right_->bind_input_dimension(dimension);
}

int CompositeKernel::input_dimension() const {
  return std::max(left_->input_dimension(), right_->input_dimension());
}

int CompositeKernel::num_hyperparameters() const {
  return left_->num_hyperparameters() + right_->num_hyperparameters();
}

std::vector<Hyperparameter> CompositeKernel::hyperparameters() const {
  auto params = left_->hyperparameters();
  for (auto& p : right_->hyperparameters()) params.push_back(p);
  // Two leaves of the same kind (rbf + rbf) would share names: number the repeats "rbf#2.…".
  std::map<std::string, int> seen;
  for (auto& p : params) {
    const int count = ++seen[p.name];
    if (count > 1) {
      const auto dot = p.name.find('.');
      p.name.insert(dot == std::string::npos ? p.name.size() : dot, "#" + std::to_string(count));
    }
  }
  return params;
}

int CompositeKernel::set_bounds(const std::string& group, double lower, double upper) {
  return left_->set_bounds(group, lower, upper) + right_->set_bounds(group, lower, upper);
}

void CompositeKernel::assign_log_hyperparameters(const double* log_theta) {
  const int n_left = left_->num_hyperparameters();
  left_->set_log_hyperparameters(Eigen::Map<const Eigen::VectorXd>(log_theta, n_left));
  right_->set_log_hyperparameters(
      Eigen::Map<const Eigen::VectorXd>(log_theta + n_left, right_->num_hyperparameters()));
}

std::string CompositeKernel::operand_string(const Kernel& operand, bool is_product) const {
  // A sum inside a product needs parentheses; everything else binds tightly enough.
  const bool needs_parens = is_product && operand.binds_looser_than_product();
  return needs_parens ? "(" + operand.to_string() + ")" : operand.to_string();
}

void CompositeKernel::size_scratch(Eigen::Index n, Eigen::Index d) const {
  if (scratch_left_k_.size() != n) {
    scratch_left_k_.resize(n);
    scratch_right_k_.resize(n);
  }
  if (scratch_left_dk_.rows() != n || scratch_left_dk_.cols() != d) {
    scratch_left_dk_.resize(n, d);
    scratch_right_dk_.resize(n, d);
  }
}

// --- sum -------------------------------------------------------------------------------------
SumKernel::SumKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right)
    : CompositeKernel(std::move(left), std::move(right)) {}

std::unique_ptr<Kernel> SumKernel::clone() const {
  return std::unique_ptr<Kernel>(new SumKernel(*this));
}

std::string SumKernel::to_string() const {
  return operand_string(*left_, false) + "+" + operand_string(*right_, false);
}

void SumKernel::gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const {
  Eigen::MatrixXd other;
  left_->gram(X, K);
  right_->gram(X, other);
  K += other;
}

void SumKernel::gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               std::vector<Eigen::MatrixXd>& dK) const {
  std::vector<Eigen::MatrixXd> right_dK;
  left_->gram_gradients(X, dK);
  right_->gram_gradients(X, right_dK);
  for (auto& m : right_dK) dK.push_back(std::move(m));
}

void SumKernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                        const Eigen::Ref<const Eigen::MatrixXd>& W,
                                        Eigen::Ref<Eigen::VectorXd> out) const {
  const int n_left = left_->num_hyperparameters();
  left_->contract_gram_gradients(X, W, out.head(n_left));
  right_->contract_gram_gradients(X, W, out.tail(right_->num_hyperparameters()));
}

void SumKernel::contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                         const Eigen::Ref<const Eigen::MatrixXd>& B,
                                         const Eigen::Ref<const Eigen::MatrixXd>& W,
                                         Eigen::Ref<Eigen::VectorXd> out) const {
  contract_and_sum(*this, A, B, W, out);
}

void SumKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
  // A constant operand (const, white: 0) is added as a number, not as a matrix.
  if (has_constant_cross(*right_) || has_constant_cross(*left_)) {
    const bool right_constant = has_constant_cross(*right_);
    (right_constant ? left_ : right_)->cross(A, B, K);
    const double s = constant_cross_value(right_constant ? *right_ : *left_);
    if (s != 0.0) K.array() += s;
    return;
  }
  Eigen::MatrixXd other;
  left_->cross(A, B, K);
  right_->cross(A, B, other);
  K += other;
}

void SumKernel::cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::MatrixXd>& X,
                            Eigen::Ref<Eigen::VectorXd> k,
                            Eigen::Ref<Eigen::MatrixXd>* dk_dx) const {
  size_scratch(X.rows(), X.cols());
  left_->cross_point(x, X, k, dk_dx);
  if (dk_dx) {
    Eigen::Ref<Eigen::MatrixXd> right_dk(scratch_right_dk_);
    right_->cross_point(x, X, scratch_right_k_, &right_dk);
    *dk_dx += scratch_right_dk_;
  } else {
    right_->cross_point(x, X, scratch_right_k_, nullptr);
  }
  k += scratch_right_k_;
}

double SumKernel::prior_variance() const {
  return left_->prior_variance() + right_->prior_variance();
}

double SumKernel::noise_variance() const {
  return left_->noise_variance() + right_->noise_variance();
}

// --- product ---------------------------------------------------------------------------------
ProductKernel::ProductKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right)
    : CompositeKernel(std::move(left), std::move(right)) {}

std::unique_ptr<Kernel> ProductKernel::clone() const {
  return std::unique_ptr<Kernel>(new ProductKernel(*this));
}

std::string ProductKernel::to_string() const {
  return operand_string(*left_, true) + "*" + operand_string(*right_, true);
}

void ProductKernel::gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const {
  Eigen::MatrixXd other;
  left_->gram(X, K);
  right_->gram(X, other);
  K.array() *= other.array();
}

void ProductKernel::gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                   std::vector<Eigen::MatrixXd>& dK) const {
  Eigen::MatrixXd K_left, K_right;
  left_->gram(X, K_left);
  right_->gram(X, K_right);
  std::vector<Eigen::MatrixXd> right_dK;
  left_->gram_gradients(X, dK);
  right_->gram_gradients(X, right_dK);
  for (auto& m : dK) m.array() *= K_right.array();
  for (auto& m : right_dK) {
    m.array() *= K_left.array();
    dK.push_back(std::move(m));
  }
}

void ProductKernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                            const Eigen::Ref<const Eigen::MatrixXd>& W,
                                            Eigen::Ref<Eigen::VectorXd> out) const {
  // Σ W ∘ (∂K_a ∘ K_b) = Σ (W ∘ K_b) ∘ ∂K_a: each side contracts against W weighted by the other.
  const int n_left = left_->num_hyperparameters();
  Eigen::MatrixXd weighted;
  right_->gram(X, weighted);
  weighted.array() *= W.array();
  left_->contract_gram_gradients(X, weighted, out.head(n_left));
  left_->gram(X, weighted);
  weighted.array() *= W.array();
  right_->contract_gram_gradients(X, weighted, out.tail(right_->num_hyperparameters()));
}

void ProductKernel::contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                             const Eigen::Ref<const Eigen::MatrixXd>& B,
                                             const Eigen::Ref<const Eigen::MatrixXd>& W,
                                             Eigen::Ref<Eigen::VectorXd> out) const {
  contract_and_sum(*this, A, B, W, out);
}

void ProductKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
  // A constant operand scales the other one's matrix, as a number.
  if (has_constant_cross(*right_) || has_constant_cross(*left_)) {
    const bool right_constant = has_constant_cross(*right_);
    (right_constant ? left_ : right_)->cross(A, B, K);  // also when s = 0: it checks A and B
    K.array() *= constant_cross_value(right_constant ? *right_ : *left_);
    return;
  }
  Eigen::MatrixXd other;
  left_->cross(A, B, K);
  right_->cross(A, B, other);
  K.array() *= other.array();
}

void ProductKernel::cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::MatrixXd>& X,
                                Eigen::Ref<Eigen::VectorXd> k,
                                Eigen::Ref<Eigen::MatrixXd>* dk_dx) const {
  size_scratch(X.rows(), X.cols());
  if (!dk_dx) {
    left_->cross_point(x, X, k, nullptr);
    right_->cross_point(x, X, scratch_right_k_, nullptr);
    k.array() *= scratch_right_k_.array();
    return;
  }
  Eigen::Ref<Eigen::MatrixXd> left_dk(scratch_left_dk_);
  Eigen::Ref<Eigen::MatrixXd> right_dk(scratch_right_dk_);
  left_->cross_point(x, X, scratch_left_k_, &left_dk);
  right_->cross_point(x, X, scratch_right_k_, &right_dk);
  // Product rule, row by row: ∂(k_a k_b) = ∂k_a · k_b + k_a · ∂k_b.
  for (Eigen::Index d = 0; d < X.cols(); ++d) {
    dk_dx->col(d).array() = scratch_left_dk_.col(d).array() * scratch_right_k_.array() +
                            scratch_left_k_.array() * scratch_right_dk_.col(d).array();
  }
  k.array() = scratch_left_k_.array() * scratch_right_k_.array();
}

double ProductKernel::prior_variance() const {
  return left_->prior_variance() * right_->prior_variance();
}

double ProductKernel::noise_variance() const {
  // (p_a + n_a)(p_b + n_b) − p_a p_b: the part of a new observation's variance that is noise.
  const double pa = left_->prior_variance(), na = left_->noise_variance();
  const double pb = right_->prior_variance(), nb = right_->noise_variance();
  return (pa + na) * (pb + nb) - pa * pb;
}

void CompositeKernel::append_length_scales(std::vector<double>& out) const {
  left_->append_length_scales(out);
  right_->append_length_scales(out);
}

KernelSupport SumKernel::support(int dimension) const {
  using Kind = KernelSupport::Kind;
  const KernelSupport a = left_->support(dimension), b = right_->support(dimension);
  if (a.kind == Kind::kGlobal || b.kind == Kind::kGlobal) return {Kind::kGlobal, {}};
  if (a.kind == Kind::kCompact && b.kind == Kind::kCompact)
    return {Kind::kCompact, a.radii.cwiseMax(b.radii)};
  return a.kind == Kind::kCompact ? a : b;
}

KernelSupport ProductKernel::support(int dimension) const {
  using Kind = KernelSupport::Kind;
  const KernelSupport a = left_->support(dimension), b = right_->support(dimension);
  if (a.kind == Kind::kDiagonal || b.kind == Kind::kDiagonal) return {Kind::kDiagonal, {}};
  if (a.kind == Kind::kCompact && b.kind == Kind::kCompact)
    return {Kind::kCompact, a.radii.cwiseMin(b.radii)};
  return a.kind == Kind::kCompact ? a : b;
}

double SumKernel::contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& B,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                   Eigen::Ref<Eigen::VectorXd> out) const {
  const int n_left = left_->num_hyperparameters();
  const double left = contract_and_sum(*left_, A, B, W, out.head(n_left));
  return left + contract_and_sum(*right_, A, B, W, out.tail(right_->num_hyperparameters()));
}

double ProductKernel::contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                       const Eigen::Ref<const Eigen::MatrixXd>& B,
                                                       const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                       Eigen::Ref<Eigen::VectorXd> out) const {
  return contract_product_and_sum(*this, A, B, W, out);
}

bool SumKernel::constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const {
  double left = 0, right = 0;
  if (!operands_constant_cross(*left_, *right_, left, right, gradient)) return false;
  if (value) *value = left + right;
  return true;
}

bool ProductKernel::constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const {
  double left = 0, right = 0;
  if (!operands_constant_cross(*left_, *right_, left, right, gradient)) return false;
  if (gradient) {  // ∂(s_a s_b) = ∂s_a · s_b, s_a · ∂s_b
    gradient->head(left_->num_hyperparameters()) *= right;
    gradient->tail(right_->num_hyperparameters()) *= left;
  }
  if (value) *value = left * right;
  return true;
}

bool SumKernel::describe_scaled_distance(ScaledDistanceForm& part) const {
  ScaledDistanceForm left, right;
  return left_->describe_scaled_distance(left) && right_->describe_scaled_distance(right) &&
         combine_scaled_distance_sum(left, right, left_->num_hyperparameters(), part);
}

bool ProductKernel::describe_scaled_distance(ScaledDistanceForm& part) const {
  ScaledDistanceForm left, right;
  return left_->describe_scaled_distance(left) && right_->describe_scaled_distance(right) &&
         combine_scaled_distance_product(left, right, left_->num_hyperparameters(), part);
}

}  // namespace ilosa::kernels
