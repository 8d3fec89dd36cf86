#pragma once
// Sum and product of two kernels. Hyper-parameters are the left operand's, then the right's.
//   sum:      K = K_a + K_b,      ∂K/∂θ_a = ∂K_a/∂θ_a
//   product:  K = K_a ∘ K_b,      ∂K/∂θ_a = ∂K_a/∂θ_a ∘ K_b   (element-wise)
// Because white noise is part of each operand's gram by sample index, the gram of a product is
// exactly the element-wise product of the operands' grams (δ_ij² = δ_ij).
#include <memory>

#include "common/copyable_unique_ptr.hpp"
#include "kernels/kernel.hpp"

namespace ilosa::kernels {

class CompositeKernel : public Kernel {
 public:
  void bind_input_dimension(int dimension) override;
  int input_dimension() const override;
  int num_hyperparameters() const override;
  std::vector<Hyperparameter> hyperparameters() const override;
  int set_bounds(const std::string& group, double lower, double upper) override;
  void append_length_scales(std::vector<double>& out) const override;
  const Kernel& left() const { return *left_; }
  const Kernel& right() const { return *right_; }

 protected:
  CompositeKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right);
  CompositeKernel(const CompositeKernel&) = default;  // for clone(): the operands are cloned
  std::string operand_string(const Kernel& operand, bool is_product) const;

  copyable_unique_ptr<Kernel> left_, right_;
  // Scratch of the single-point path (sized once per N).
  mutable Eigen::VectorXd scratch_left_k_, scratch_right_k_;
  mutable Eigen::MatrixXd scratch_left_dk_, scratch_right_dk_;
  void size_scratch(Eigen::Index n, Eigen::Index d) const;

 private:
  void assign_log_hyperparameters(const double* log_theta) final;
};

class SumKernel final : public CompositeKernel {
 public:
  SumKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right);
  std::unique_ptr<Kernel> clone() const override;
  std::string to_string() const override;
  void gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const override;
  void gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                      std::vector<Eigen::MatrixXd>& dK) const override;
  void contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               const Eigen::Ref<const Eigen::MatrixXd>& W,
                               Eigen::Ref<Eigen::VectorXd> out) const override;
  void contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Ref<Eigen::VectorXd> out) const override;
  void cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
             Eigen::MatrixXd& K) const override;
  void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> k,
                   Eigen::Ref<Eigen::MatrixXd>* dk_dx) const override;
  double prior_variance() const override;
  double noise_variance() const override;
  KernelSupport support(int dimension) const override;
  bool describe_scaled_distance(ScaledDistanceForm& part) const override;
  double contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B,
                                          const Eigen::Ref<const Eigen::MatrixXd>& W,
                                          Eigen::Ref<Eigen::VectorXd> out) const override;
  bool constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const override;
  bool binds_looser_than_product() const override { return true; }
};

class ProductKernel final : public CompositeKernel {
 public:
  ProductKernel(std::unique_ptr<Kernel> left, std::unique_ptr<Kernel> right);
  std::unique_ptr<Kernel> clone() const override;
  std::string to_string() const override;
  void gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const override;
  void gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                      std::vector<Eigen::MatrixXd>& dK) const override;
  void contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               const Eigen::Ref<const Eigen::MatrixXd>& W,
                               Eigen::Ref<Eigen::VectorXd> out) const override;
  void contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Ref<Eigen::VectorXd> out) const override;
  void cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
             Eigen::MatrixXd& K) const override;
  void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> k,
                   Eigen::Ref<Eigen::MatrixXd>* dk_dx) const override;
  double prior_variance() const override;
  double noise_variance() const override;
  KernelSupport support(int dimension) const override;
  bool describe_scaled_distance(ScaledDistanceForm& part) const override;
  double contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B,
                                          const Eigen::Ref<const Eigen::MatrixXd>& W,
                                          Eigen::Ref<Eigen::VectorXd> out) const override;
  bool constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const override;
};

}  // namespace ilosa::kernels
