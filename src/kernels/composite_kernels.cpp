#include "kernels/composite_kernels.hpp"

#include <map>

#include "common/errors.hpp"

namespace ilosa::kernels {

CompositeKernel::CompositeKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right)
    : left_(std::move(left)), right_(std::move(right)) {
  ILOSA_DEMAND(left_ && right_);
}

CompositeKernel::CompositeKernel(const CompositeKernel& other)
    : Kernel(other), left_(other.left_->clone()), right_(other.right_->clone()) {}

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
  const bool needs_parens = is_product && dynamic_cast<const SumKernel*>(&operand) != nullptr;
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
  const int n_left = left_->num_hyperparameters();
  left_->contract_cross_gradients(A, B, W, out.head(n_left));
  right_->contract_cross_gradients(A, B, W, out.tail(right_->num_hyperparameters()));
}

void SumKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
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
  // As for the gram: each side contracts against W weighted by the other side's cross matrix.
  const int n_left = left_->num_hyperparameters();
  Eigen::MatrixXd weighted;
  right_->cross(A, B, weighted);
  weighted.array() *= W.array();
  left_->contract_cross_gradients(A, B, weighted, out.head(n_left));
  left_->cross(A, B, weighted);
  weighted.array() *= W.array();
  right_->contract_cross_gradients(A, B, weighted, out.tail(right_->num_hyperparameters()));
}

void ProductKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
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

}  // namespace ilosa::kernels
