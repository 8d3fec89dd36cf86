#pragma once
// Dense symmetric positive-definite factorisations through LAPACK (OpenBLAS on Debian): the
// Cholesky factor, its log-determinant, solves, and the inverse. LAPACK's blocked potrf/potri
// run near the machine's matrix-multiply rate, well above a hand-written loop.
#include <string>

#include <Eigen/Core>

namespace ilosa::gp {

/// The jitter ladder tried when a factorisation fails: jitter, jitter·growth, … up to
/// `max_attempts` tries. Each attempt is reported; none is silent.
struct JitterOptions {
  /// Added to the diagonal on the first attempt (scikit-learn's `alpha`; ILoSA uses 1e-10).
  double initial_jitter = 1e-10;
  /// Factor between attempts.
  double growth = 10.0;
  /// Number of attempts in all (1 = no ladder: fail on the first non-positive pivot).
  int max_attempts = 6;
  void validate() const;
};

/// What the ladder did.
struct FactorizationReport {
  double jitter = 0;  ///< the jitter of the successful attempt
  int attempts = 0;   ///< 1 if the first attempt succeeded
  std::string to_string() const;
};

/// In-place lower Cholesky of `A` (n × n block, leading dimension lda): A = L Lᵀ in the lower
/// triangle; the strict upper triangle is not referenced. Returns false if not positive definite.
bool cholesky_in_place(double* A, int n, int lda);

/// Factorises `K + jitter·I` for jitter from the ladder; on success `L` holds the lower factor.
/// Throws NumericalError naming the last jitter tried when every attempt fails.
FactorizationReport factorize_with_jitter(const Eigen::Ref<const Eigen::MatrixXd>& K,
                                          const JitterOptions& options, Eigen::MatrixXd& L);

/// Overwrites the lower factor L (lower triangle) by the lower triangle of (L Lᵀ)⁻¹.
void inverse_from_cholesky_in_place(double* L, int n, int lda);

/// Solves (L Lᵀ) X = B in place for the lower factor L.
void cholesky_solve_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L,
                             Eigen::Ref<Eigen::MatrixXd> B);

/// log det(L Lᵀ) = 2 Σ log L_ii.
double log_determinant_from_cholesky(const Eigen::Ref<const Eigen::MatrixXd>& L);

/// Sets the BLAS library's own thread count (OpenBLAS); callers that run several factorisations
/// in parallel set it to 1 so that the threads do not oversubscribe the cores.
void set_blas_threads(int threads);
/// The BLAS library in use and its configuration, for reports (e.g. "OpenBLAS 0.3.21 ...").
std::string blas_description();

/// y = A x for the symmetric A whose lower triangle is stored (n × n, leading dimension lda).
void symmetric_matrix_vector(const double* A, int n, int lda, const double* x, double* y);

/// C = alpha A Bᵀ + beta C through BLAS dgemm (about 1.5× Eigen's own product on this machine
/// for the M × M by M × chunk products of the sparse GPs).
void multiply_transposed(double alpha, const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::MatrixXd>& B, double beta,
                         Eigen::Ref<Eigen::MatrixXd> C);

/// B := L⁻¹ B for the lower triangle of L, through BLAS dtrsm.
void lower_triangular_solve_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L,
                                     Eigen::Ref<Eigen::MatrixXd> B);
/// Lower triangle of C += A Aᵀ, through BLAS dsyrk (the strict upper triangle is untouched).
void symmetric_rank_update(const Eigen::Ref<const Eigen::MatrixXd>& A,
                           Eigen::Ref<Eigen::MatrixXd> C);

}  // namespace ilosa::gp
