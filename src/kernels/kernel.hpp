#pragma once
// Covariance functions k(a, b) with hyper-parameters in log space.
//
// Conventions (docs/kernels.md):
//  * Inputs are N × D matrices, one sample per row.
//  * Length scales follow GPML / scikit-learn: rbf(a, b) = exp(−|a − b|² / (2ℓ²)).
//  * Every hyper-parameter θ is optimised as log θ inside finite bounds [log lo, log hi]; all
//    gradients are with respect to log θ.
//  * White noise belongs to a *sample*, not to an input value: gram(X) adds it on the diagonal by
//    index, cross(A, B) never does, even when a row of A equals a row of B (two samples at the
//    same place are still two samples). Sums and products of kernels follow from this rule
//    (the gram of a product is the element-wise product of the grams).
//  * All kernels here are stationary, so ∂k(x, x)/∂x = 0 and the latent prior variance k(x, x)
//    does not depend on x.
//
// Extension point: derive from Kernel (or from DistanceKernel for a function of the scaled
// distance) and register it (register_kernel; examples/extending/cauchy_kernel.hpp). The
// registry-driven kernel contract suite then tests it (docs/extending.md).
//
// Thread safety: const methods may use per-instance scratch buffers (the single-point path is
// allocation-free), so one instance must not be used by two threads at once; clone() instead.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ilosa::kernels {

struct ScaledDistanceForm;  // kernels/scaled_distance_form.hpp

/// One scalar hyper-parameter, in natural units, with its box.
struct Hyperparameter {
  std::string name;  ///< unique within a kernel, e.g. "rbf.length_scale[1]"
  double value = 1;  ///< natural value θ (> 0)
  double lower = 0;  ///< θ lower bound (> 0)
  double upper = 0;  ///< θ upper bound (> lower)
};

/// What a kernel contributes between two distinct samples, and how far (Kernel::support()).
struct KernelSupport {
  enum class Kind {
    kDiagonal,  ///< nothing: a sample correlates with itself only (white noise)
    kCompact,   ///< zero where some |a_d − b_d| ≥ radii(d) (wendland)
    kGlobal,    ///< every pair (const, rbf, matern, rq)
  };
  Kind kind = Kind::kGlobal;
  Eigen::VectorXd radii;  ///< support radius per input dimension (m), kCompact only
};

class Kernel {
 public:
  Kernel() = default;
  virtual ~Kernel() = default;
  Kernel& operator=(const Kernel&) = delete;

  /// A deep copy with the same hyper-parameters (use one per thread).
  virtual std::unique_ptr<Kernel> clone() const = 0;

  /// A spec string that parses to an identical kernel, values and bounds included.
  virtual std::string to_string() const = 0;

  /// Fixes the input dimension D. ARD length scales given as one value are broadcast to D;
  /// a length-scale list of another size is an InvalidInput error. Idempotent for the same D.
  virtual void bind_input_dimension(int dimension) = 0;
  /// The bound input dimension, or 0 if the kernel accepts any (e.g. const, white, isotropic).
  virtual int input_dimension() const = 0;

  virtual int num_hyperparameters() const = 0;
  /// Natural values, names and bounds, in the order of log_hyperparameters().
  virtual std::vector<Hyperparameter> hyperparameters() const = 0;
  Eigen::VectorXd log_hyperparameters() const;
  Eigen::VectorXd log_lower_bounds() const;
  Eigen::VectorXd log_upper_bounds() const;
  /// Sets log θ. Values need not be inside the bounds (optimisers keep them there) but must be
  /// finite; a wrong size or a non-finite value is an InvalidInput error.
  void set_log_hyperparameters(const Eigen::Ref<const Eigen::VectorXd>& log_theta);

  /// Replaces the bounds of a parameter group, e.g. "rbf.length_scale" (all its dimensions),
  /// "const.value", "white.noise", "rq.alpha", in every leaf of that kind; values outside the new
  /// bounds are moved onto them. Returns how many hyper-parameters changed bounds (0: no such
  /// group). Bounds must satisfy 0 < lower < upper < inf.
  virtual int set_bounds(const std::string& group, double lower, double upper) = 0;

  /// K(X, X) for the N training samples in X (white noise on the diagonal, by index).
  virtual void gram(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::MatrixXd& K) const = 0;
  /// ∂K(X, X)/∂ log θ_i for every hyper-parameter i, as whole N × N matrices.
  virtual void gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                              std::vector<Eigen::MatrixXd>& dK) const = 0;
  /// out_i = Σ_jk W_jk ∂K_jk/∂ log θ_i for every hyper-parameter i, for a symmetric W: the
  /// trace terms of the log-marginal-likelihood gradient without materialising one N × N
  /// matrix per hyper-parameter. The default goes through gram_gradients().
  virtual void contract_gram_gradients(const Eigen::Ref<const Eigen::MatrixXd>& X,
                                       const Eigen::Ref<const Eigen::MatrixXd>& W,
                                       Eigen::Ref<Eigen::VectorXd> out) const;
  /// out_i = Σ_jk W_jk ∂K(A, B)_jk/∂ log θ_i for every hyper-parameter i (W: |A| × |B|), the
  /// cross-covariance counterpart of contract_gram_gradients: rows of A and B are distinct
  /// samples, so white noise never contributes. Costs one pass over the |A|·|B| pairs, without
  /// materialising ∂K(A, B) (the sparse-GP gradients contract K_uf this way).
  virtual void contract_cross_gradients(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                        const Eigen::Ref<const Eigen::MatrixXd>& B,
                                        const Eigen::Ref<const Eigen::MatrixXd>& W,
                                        Eigen::Ref<Eigen::VectorXd> out) const = 0;
  /// contract_cross_gradients that also returns Σ W ∘ K(A, B): the contraction a constant factor
  /// of a product needs (Σ W ∘ ∂(cK)/∂ log c). The default runs the contraction, then forms
  /// K(A, B); distance kernels and the composites get both from one pass over the pairs.
  virtual double contract_cross_gradients_and_sum(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& B,
                                                  const Eigen::Ref<const Eigen::MatrixXd>& W,
                                                  Eigen::Ref<Eigen::VectorXd> out) const;
  /// K(A, B), rows of A against rows of B, as distinct samples (no white noise).
  virtual void cross(const Eigen::Ref<const Eigen::MatrixXd>& A,
                     const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::MatrixXd& K) const = 0;
  /// The single-point path: k(x, X_j) for all rows j of X into `k` (size N), and, if `dk_dx` is
  /// not null, ∂k(x, X_j)/∂x_d into row j of `dk_dx` (N × D). Allocates nothing once the
  /// kernel has seen this N. `x` has D entries.
  virtual void cross_point(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::MatrixXd>& X,
                           Eigen::Ref<Eigen::VectorXd> k,
                           Eigen::Ref<Eigen::MatrixXd>* dk_dx) const = 0;
  /// k(a, b) for two distinct samples a and b (D entries each; no white noise).
  double value(const Eigen::Ref<const Eigen::VectorXd>& a,
               const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// The diagonal of gram(X) without forming it: k(x_i, x_i) + noise for each row.
  Eigen::VectorXd gram_diagonal(const Eigen::Ref<const Eigen::MatrixXd>& X) const;

  /// Latent prior variance k(x, x) of a new sample (no white noise); stationary kernels only.
  virtual double prior_variance() const = 0;
  /// Variance a new *observation* adds on top of prior_variance() (the white-noise part).
  virtual double noise_variance() const = 0;

  // Capabilities: what regressors and stabilisers ask of a kernel, instead of probing its type.
  /// The support over `dimension` inputs (the compact GP's neighbour search); the default is
  /// global. A sum reaches as far as its widest term, a product as its narrowest.
  virtual KernelSupport support(int dimension) const;
  /// Appends the length scales of every distance term, left to right (one per input of an ARD
  /// term, one of an isotropic term); the default has none (the stabiliser's calibration).
  virtual void append_length_scales(std::vector<double>& out) const;
  /// Whether k(a, b) depends on a − b only: every kernel here is, and the regressors' ∇Σ and
  /// prior_variance() assume it. A kernel that is not says so, and they refuse it.
  virtual bool is_stationary() const { return true; }
  /// Which part of the form c · f(r²) + σ² δ this kernel is (kernels/scaled_distance_form.hpp:
  /// the exact GP's fused training objective), with parameter positions counted from this
  /// kernel's first; false if it is none. The default is none: the objective then walks the
  /// kernel tree, which is slower but exact for every kernel.
  virtual bool describe_scaled_distance(ScaledDistanceForm& part) const;
  /// Whether K(A, B) is one number s for every pair of distinct samples (const: c; white: 0;
  /// sums and products of those); if so, writes s to *value and ∂s/∂ log θ to *gradient (each
  /// when not null). The composites then take such an operand as a number, not a matrix. The
  /// default: it is not.
  virtual bool constant_cross(double* value, Eigen::Ref<Eigen::VectorXd>* gradient) const;
  /// Whether the spec of this kernel needs parentheses as an operand of a product (a sum does).
  virtual bool binds_looser_than_product() const { return false; }

 protected:
  /// Copying is for clone() only (polymorphic: copy through clone, never by value).
  Kernel(const Kernel&) = default;
  /// Sets natural values from log θ; called by set_log_hyperparameters after checks.
  virtual void assign_log_hyperparameters(const double* log_theta) = 0;
};

/// Formats a number so that it parses back to the same double.
std::string format_number(double value);

/// True if `value` lies in [lower, upper] up to round-off (1e-12 relative): a trained value at a
/// bound is exp(log θ) and can land one ulp beyond it, and its spec must still parse.
bool within_bounds(double value, double lower, double upper);
/// `value` moved onto [lower, upper] (use after within_bounds: it only removes round-off).
double onto_bounds(double value, double lower, double upper);

}  // namespace ilosa::kernels
