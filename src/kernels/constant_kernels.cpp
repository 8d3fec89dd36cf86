#include "kernels/constant_kernels.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace ilosa::kernels {

ScalarKernel::ScalarKernel(std::string name, std::string parameter, double value, double lower,
                           double upper)
    : value_(value),
      name_(std::move(name)),
      parameter_(std::move(parameter)),
      lower_(lower),
      upper_(upper) {
  require(std::isfinite(value) && value > 0, "kernel '", name_, "': ", parameter_,
          " must be > 0, got ", value);
  require(lower > 0 && upper > lower, "kernel '", name_,
          "': bounds must satisfy 0 < lower < upper, got [", lower, ", ", upper, "]");
  require(within_bounds(value, lower, upper), "kernel '", name_, "': ", parameter_, " ", value,
          " is outside its bounds [", lower, ", ", upper, "]");
  value_ = onto_bounds(value, lower, upper);
}

std::string ScalarKernel::to_string() const {
  return name_ + "(" + parameter_ + "=" + format_number(value_) + ",bounds=[" +
         format_number(lower_) + "," + format_number(upper_) + "])";
}

void ScalarKernel::bind_input_dimension(int dimension) {
  require(dimension > 0, "kernel '", name_, "': input dimension must be > 0, got ", dimension);
}

std::vector<Hyperparameter> ScalarKernel::hyperparameters() const {
  return {{name_ + "." + parameter_, value_, lower_, upper_}};
}

int ScalarKernel::set_bounds(const std::string& group, double lower, double upper) {
  if (group != name_ + "." + parameter_) return 0;
  require(lower > 0 && upper > lower && std::isfinite(upper), "bounds of '", group,
          "' must satisfy 0 < lower < upper < inf, got [", lower, ", ", upper, "]");
  lower_ = lower;
  upper_ = upper;
  value_ = std::min(std::max(value_, lower), upper);
  return 1;
}

void ScalarKernel::assign_log_hyperparameters(const double* log_theta) {
  value_ = std::exp(log_theta[0]);
}

// --- const -----------------------------------------------------------------------------------
ConstantKernel::ConstantKernel(double value, double lower, double upper)
    : ScalarKernel("const", "value", value, lower, upper) {}

std::unique_ptr<Kernel> ConstantKernel::clone() const {
  return std::unique_ptr<Kernel>(new ConstantKernel(*this));
}

void ConstantKernel::gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const {
  K.setConstant(X.rows(), X.rows(), value_);
}

void ConstantKernel::gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                    std::vector<Eigen::MatrixXd>& dK) const {
  dK.resize(1);
  dK[0].setConstant(X.rows(), X.rows(), value_);  // ∂c/∂ log c = c
}

void ConstantKernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& /*X*/,
                                             const Eigen::Ref<const Eigen::MatrixXd>& W,
                                             Eigen::Ref<Eigen::VectorXd> out) const {
  out(0) = value_ * W.sum();
}

void ConstantKernel::contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& /*A*/,
                                              const Eigen::Ref<const Eigen::MatrixXd>& /*B*/,
                                              const Eigen::Ref<const Eigen::MatrixXd>& W,
                                              Eigen::Ref<Eigen::VectorXd> out) const {
  out(0) = value_ * W.sum();
}

void ConstantKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                           const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
  K.setConstant(A.rows(), B.rows(), value_);
}

void ConstantKernel::cross_point(const Eigen::Ref<const Eigen::VectorXd>& /*x*/,
                                 const Eigen::Ref<const Eigen::MatrixXd>& /*X*/,
                                 Eigen::Ref<Eigen::VectorXd> k,
                                 Eigen::Ref<Eigen::MatrixXd>* dk_dx) const {
  k.setConstant(value_);
  if (dk_dx) dk_dx->setZero();
}

// --- white -----------------------------------------------------------------------------------
WhiteKernel::WhiteKernel(double noise, double lower, double upper)
    : ScalarKernel("white", "noise", noise, lower, upper) {}

std::unique_ptr<Kernel> WhiteKernel::clone() const {
  return std::unique_ptr<Kernel>(new WhiteKernel(*this));
}

void WhiteKernel::gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const {
  K = Eigen::MatrixXd::Identity(X.rows(), X.rows()) * value_;  // by sample index
}

void WhiteKernel::gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                 std::vector<Eigen::MatrixXd>& dK) const {
  dK.resize(1);
  dK[0] = Eigen::MatrixXd::Identity(X.rows(), X.rows()) * value_;
}

void WhiteKernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& /*X*/,
                                          const Eigen::Ref<const Eigen::MatrixXd>& W,
                                          Eigen::Ref<Eigen::VectorXd> out) const {
  out(0) = value_ * W.trace();
}

void WhiteKernel::contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& /*A*/,
                                           const Eigen::Ref<const Eigen::MatrixXd>& /*B*/,
                                           const Eigen::Ref<const Eigen::MatrixXd>& /*W*/,
                                           Eigen::Ref<Eigen::VectorXd> out) const {
  out(0) = 0;  // distinct samples never share noise: K(A, B) does not depend on σ²
}

void WhiteKernel::cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const {
  K.setZero(A.rows(), B.rows());  // distinct samples never share noise
}

void WhiteKernel::cross_point(const Eigen::Ref<const Eigen::VectorXd>& /*x*/,
                              const Eigen::Ref<const Eigen::MatrixXd>& /*X*/,
                              Eigen::Ref<Eigen::VectorXd> k,
                              Eigen::Ref<Eigen::MatrixXd>* dk_dx) const {
  k.setZero();
  if (dk_dx) dk_dx->setZero();
}

std::unique_ptr<Kernel> make_const(KernelArguments& args) {
  const double value = args.take_value("value", 1.0);
  const auto [lower, upper] = args.take_bounds("bounds", {1e-5, 1e5});
  args.require_all_taken();
  return std::make_unique<ConstantKernel>(value, lower, upper);
}

std::unique_ptr<Kernel> make_white(KernelArguments& args) {
  const double noise = args.take_value("noise", 1.0);
  const auto [lower, upper] = args.take_bounds("bounds", {1e-5, 1e5});
  args.require_all_taken();
  return std::make_unique<WhiteKernel>(noise, lower, upper);
}

KernelSupport WhiteKernel::support(int /*dimension*/) const {
  return {KernelSupport::Kind::kDiagonal, {}};
}

bool ConstantKernel::describe_scaled_distance(ScaledDistanceForm& part) const {
  part = ScaledDistanceForm{};
  part.scale_index = 0;
  part.scale = value_;
  return true;
}

bool ConstantKernel::constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const {
  if (value) *value = value_;
  if (gradient) (*gradient)(0) = value_;  // ∂c/∂ log c = c
  return true;
}

bool WhiteKernel::constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const {
  if (value) *value = 0.0;
  if (gradient) (*gradient)(0) = 0.0;
  return true;
}

bool WhiteKernel::describe_scaled_distance(ScaledDistanceForm& part) const {
  part = ScaledDistanceForm{};
  part.noise_index = 0;
  part.noise = value_;
  return true;
}

}  // namespace ilosa::kernels
