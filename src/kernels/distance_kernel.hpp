#pragma once
// Kernels that are a function of the scaled squared distance
//     r² = Σ_d (a_d − b_d)² / ℓ_d²        (ARD: one ℓ per input dimension; isotropic: one ℓ)
// k(a, b) = f(r²). A subclass gives f and df/dr² (and the gradients of its own shape
// parameters, if any); this class does the distances, the length-scale gradients
//     ∂k/∂ log ℓ_d = f'(r²) · (−2 (a_d − b_d)² / ℓ_d²)
// and the input gradient ∂k/∂a_d = f'(r²) · 2 (a_d − b_d) / ℓ_d².
#include <string>
#include <vector>

#include "kernels/kernel.hpp"

namespace ilosa::kernels {

/// Throws InvalidInput unless 0 < lower < upper < inf, naming the parameter group.
void check_new_bounds(const std::string& group, double lower, double upper);

/// A hyper-parameter's value and bounds as parsed from a spec.
struct ParameterSetting {
  std::vector<double> values;  ///< one value, or one per input dimension (ARD length scales)
  double lower = 0;
  double upper = 0;
};

class DistanceKernel : public Kernel {
 public:
  int num_hyperparameters() const override;
  std::vector<Hyperparameter> hyperparameters() const override;
  void bind_input_dimension(int dimension) override;
  int input_dimension() const override { return dimension_; }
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
  /// Both from the same single pass over the pairs, column by column of W on scratch buffers
  /// (no |A| × |B| temporaries).
  double contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                          const Eigen::Ref<const Eigen::MatrixXd>& B,
                                          const Eigen::Ref<const Eigen::MatrixXd>& W,
                                          Eigen::Ref<Eigen::VectorXd> out) const override;
  void cross(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::MatrixXd>& B,
             Eigen::MatrixXd& K) const override;
  void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::VectorXd> k,
                   Eigen::Ref<Eigen::MatrixXd>* dk_dx) const override;
  int set_bounds(const std::string& group, double lower, double upper) override;
  double prior_variance() const override { return 1.0; }
  double noise_variance() const override { return 0.0; }
  void append_length_scales(std::vector<double>& out) const override;
  /// The profile f of c · f(r²) + σ² δ, unless f has shape parameters.
  bool describe_scaled_distance(ScaledDistanceForm& part) const override;

  bool ard() const { return ard_; }
  const Eigen::VectorXd& length_scales() const { return length_scale_; }
  /// The length scale of input dimension d (the one shared value when isotropic).
  double length_scale_of(Eigen::Index d) const { return length_scale_(ard_ ? d : 0); }
  /// True if f has parameters beyond the length scales (rq's α).
  bool has_shape_parameters() const { return !shape_parameters().empty(); }
  /// f(r²) into k and, if dk_dr2 is not null, f'(r²), element-wise: the profile alone, for
  /// callers that form the scaled distances themselves (gp's fused training objective).
  /// `k` may alias `r2`.
  void evaluate_profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
                        Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const {
    profile(r2, k, dk_dr2);
  }

 protected:
  DistanceKernel(std::string name, bool ard, const ParameterSetting& length_scale);

  /// f(r²) into k and, if dk_dr2 is not null, f'(r²) into *dk_dr2, element-wise.
  virtual void profile(const Eigen::Ref<const Eigen::ArrayXd>& r2, Eigen::Ref<Eigen::ArrayXd> k,
                       Eigen::Ref<Eigen::ArrayXd>* dk_dr2) const = 0;
  /// Shape parameters beyond the length scales (e.g. rq's α), in log space.
  virtual std::vector<Hyperparameter> shape_parameters() const { return {}; }
  virtual void assign_log_shape_parameters(const double* /*log_theta*/) {}
  /// ∂k/∂ log(shape parameter i), element-wise from r² and k = f(r²).
  virtual void shape_gradient(int /*index*/, const Eigen::Ref<const Eigen::ArrayXd>& /*r2*/,
                              const Eigen::Ref<const Eigen::ArrayXd>& /*k*/,
                              Eigen::Ref<Eigen::ArrayXd> /*out*/) const {}
  /// set_bounds for a shape parameter group; returns the number of parameters changed.
  virtual int set_shape_bounds(const std::string& /*group*/, double /*lower*/, double /*upper*/) {
    return 0;
  }
  /// Extra "key=value" items for to_string (shape parameters), each starting with ','.
  virtual std::string shape_spec() const { return ""; }
  void copy_state_to(DistanceKernel& other) const;

  const std::string& name() const { return name_; }

 private:
  void assign_log_hyperparameters(const double* log_theta) final;
  int num_length_scales() const { return static_cast<int>(length_scale_.size()); }
  /// r² between all rows of A and all rows of B.
  void squared_distances(const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& r2) const;
  void check_dimension(Eigen::Index columns, const char* what) const;
  /// r², f(r²) and f'(r²) over all pairs (rows of A, rows of B): what every gradient path
  /// starts from (the gram is A = B = X).
  void pair_profile(const Eigen::Ref<const Eigen::MatrixXd>& A,
                    const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& r2,
                    Eigen::MatrixXd& k, Eigen::MatrixXd& dk_dr2) const;
  /// Σ W ∘ ∂K(A, B)/∂ log θ from the pair profile (dk_dr2 is overwritten).
  void contract_pairs(const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::MatrixXd>& B,
                      const Eigen::Ref<const Eigen::MatrixXd>& W, const Eigen::MatrixXd& r2,
                      const Eigen::MatrixXd& k, Eigen::MatrixXd& dk_dr2,
                      Eigen::Ref<Eigen::VectorXd> out) const;

  std::string name_;
  bool ard_ = false;
  int dimension_ = 0;
  Eigen::VectorXd length_scale_;
  double length_scale_lower_ = 0;
  double length_scale_upper_ = 0;
  // Scratch of the single-point path (sized once per N).
  mutable Eigen::ArrayXd scratch_r2_, scratch_dk_;
  // Scratch of contract_cross_gradients_and_sum: A scaled by 1/ℓ, one column of squared scaled
  // differences per dimension, and r², f, f', a shape gradient for one column of W.
  mutable Eigen::ArrayXXd scratch_scaled_a_, scratch_squares_;
  mutable Eigen::ArrayXd scratch_col_r2_, scratch_col_k_, scratch_col_dk_, scratch_col_shape_;
};

}  // namespace ilosa::kernels
