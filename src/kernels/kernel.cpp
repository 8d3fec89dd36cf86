#include "kernels/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"

namespace ilosa::kernels {

Eigen::VectorXd Kernel::log_hyperparameters() const {
  const auto params = hyperparameters();
  Eigen::VectorXd out(static_cast<Eigen::Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) out(i) = std::log(params[i].value);
  return out;
}

Eigen::VectorXd Kernel::log_lower_bounds() const {
  const auto params = hyperparameters();
  Eigen::VectorXd out(static_cast<Eigen::Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) out(i) = std::log(params[i].lower);
  return out;
}

Eigen::VectorXd Kernel::log_upper_bounds() const {
  const auto params = hyperparameters();
  Eigen::VectorXd out(static_cast<Eigen::Index>(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) out(i) = std::log(params[i].upper);
  return out;
}

void Kernel::set_log_hyperparameters(const Eigen::Ref<const Eigen::VectorXd>& log_theta) {
  require(log_theta.size() == num_hyperparameters(), "kernel '", to_string(), "' has ",
          num_hyperparameters(), " hyper-parameters, got ", log_theta.size(), " values");
  for (Eigen::Index i = 0; i < log_theta.size(); ++i) {
    require(std::isfinite(log_theta(i)), "log hyper-parameter ", i, " of kernel '", to_string(),
            "' must be finite, got ", log_theta(i));
  }
  const Eigen::VectorXd copy = log_theta;  // a contiguous copy for the leaf kernels
  assign_log_hyperparameters(copy.data());
}

void Kernel::contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                     const Eigen::Ref<const Eigen::MatrixXd>& W,
                                     Eigen::Ref<Eigen::VectorXd> out) const {
  std::vector<Eigen::MatrixXd> dK;
  gram_gradients(X, dK);
  for (std::size_t i = 0; i < dK.size(); ++i) {
    out(static_cast<Eigen::Index>(i)) = (W.array() * dK[i].array()).sum();
  }
}

double Kernel::value(const Eigen::Ref<const Eigen::VectorXd>& a,
                     const Eigen::Ref<const Eigen::VectorXd>& b) const {
  Eigen::MatrixXd K;
  cross(a.transpose(), b.transpose(), K);
  return K(0, 0);
}

Eigen::VectorXd Kernel::gram_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& X) const {
  // Stationary kernels: the same prior variance at every input, plus each sample's own noise.
  return Eigen::VectorXd::Constant(X.rows(), prior_variance() + noise_variance());
}

bool within_bounds(double value, double lower, double upper) {
  constexpr double kRoundOff = 1e-12;
  return value >= lower * (1 - kRoundOff) && value <= upper * (1 + kRoundOff);
}

double onto_bounds(double value, double lower, double upper) {
  return std::min(upper, std::max(lower, value));
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  // Prefer the shortest representation that parses back exactly.
  for (int precision = 6; precision < 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buffer;
}

KernelSupport Kernel::support(int /*dimension*/) const { return {}; }

void Kernel::append_length_scales(std::vector<double>& /*out*/) const {}

bool Kernel::describe_scaled_distance(ScaledDistanceForm& /*part*/) const { return false; }

bool Kernel::constant_cross(double* /*value*/, Eigen::Ref<Eigen::VectorXd>* /*gradient*/) const {
  return false;
}

double Kernel::contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                const Eigen::Ref<const Eigen::MatrixXd>& B,
                                                const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                Eigen::Ref<Eigen::VectorXd> out) const {
  contract_cross_gradients(A, B, W, out);
  Eigen::MatrixXd K;
  cross(A, B, K);
  return (W.array() * K.array()).sum();
}

}  // namespace ilosa::kernels
