#pragma once
// const: k(a, b) = c (a signal variance when multiplied with a correlation kernel).
// white: k = σ² for a sample with itself (by index, on the training diagonal), 0 otherwise.
#include <memory>

#include "kernels/kernel.hpp"
#include "kernels/kernel_arguments.hpp"

namespace ilosa::kernels {

/// A kernel with one positive hyper-parameter and no dependence on the input values.
class ScalarKernel : public Kernel {
 public:
  std::string to_string() const override;
  void bind_input_dimension(int dimension) override;
  int input_dimension() const override { return 0; }
  int num_hyperparameters() const override { return 1; }
  std::vector<Hyperparameter> hyperparameters() const override;
  int set_bounds(const std::string& group, double lower, double upper) override;
  double value() const { return value_; }

 protected:
  ScalarKernel(std::string name, std::string parameter, double value, double lower, double upper);
  ScalarKernel(const ScalarKernel&) = default;

  double value_;

 private:
  void assign_log_hyperparameters(const double* log_theta) final;
  std::string name_, parameter_;
  double lower_, upper_;
};

class ConstantKernel final : public ScalarKernel {
 public:
  ConstantKernel(double value, double lower, double upper);
  std::unique_ptr<Kernel> clone() const override;
  void gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const override;
  void gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                      std::vector<Eigen::MatrixXd>& dK) const override;
  void cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
             Eigen::MatrixXd& K) const override;
  void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> k,
                   Eigen::Ref<Eigen::MatrixXd>* dk_dx) const override;
  void contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               const Eigen::Ref<const Eigen::MatrixXd>& W,
                               Eigen::Ref<Eigen::VectorXd> out) const override;
  void contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Ref<Eigen::VectorXd> out) const override;
  double prior_variance() const override { return value_; }
  double noise_variance() const override { return 0.0; }
  /// The scale c of c · f(r²) + σ² δ.
  bool describe_scaled_distance(ScaledDistanceForm& part) const override;
  /// c between any two samples.
  bool constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const override;
};

class WhiteKernel final : public ScalarKernel {
 public:
  WhiteKernel(double noise, double lower, double upper);
  std::unique_ptr<Kernel> clone() const override;
  void gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const override;
  void gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                      std::vector<Eigen::MatrixXd>& dK) const override;
  void cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
             Eigen::MatrixXd& K) const override;
  void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> k,
                   Eigen::Ref<Eigen::MatrixXd>* dk_dx) const override;
  void contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                               const Eigen::Ref<const Eigen::MatrixXd>& W,
                               Eigen::Ref<Eigen::VectorXd> out) const override;
  void contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                Eigen::Ref<Eigen::VectorXd> out) const override;
  double prior_variance() const override { return 0.0; }
  double noise_variance() const override { return value_; }
  KernelSupport support(int dimension) const override;
  /// The noise σ² of c · f(r²) + σ² δ.
  bool describe_scaled_distance(ScaledDistanceForm& part) const override;
  /// 0 between distinct samples.
  bool constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const override;
};

std::unique_ptr<Kernel> make_const(KernelArguments& args);
std::unique_ptr<Kernel> make_white(KernelArguments& args);

}  // namespace ilosa::kernels
