#include "gp/dense_cholesky.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "gp/blas_lapack.hpp"

namespace ilosa::gp {

void JitterOptions::validate() const {
  require(std::isfinite(initial_jitter) && initial_jitter >= 0,
          "jitter.initial_jitter must be >= 0, got ", initial_jitter);
  require(std::isfinite(growth) && growth > 1, "jitter.growth must be > 1, got ", growth);
  require(max_attempts >= 1 && max_attempts <= 20, "jitter.max_attempts must be in [1, 20], got ",
          max_attempts);
}

std::string FactorizationReport::to_string() const {
  return detail::concat("jitter ", jitter, " after ", attempts, " attempt(s)");
}

bool cholesky_in_place(double* A, int n, int lda) {
  if (n == 0) return true;
  int info = 0;
  dpotrf_("L", &n, A, &lda, &info);
  ILOSA_DEMAND(info >= 0);  // a negative info is a wrong argument: a bug here
  return info == 0;
}

FactorizationReport factorize_with_jitter(const Eigen::Ref<const Eigen::MatrixXd>& K,
                                          const JitterOptions& options, Eigen::MatrixXd& L) {
  ILOSA_DEMAND(K.rows() == K.cols());
  const int n = static_cast<int>(K.rows());
  double jitter = options.initial_jitter;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    L = K;
    L.diagonal().array() += jitter;
    if (cholesky_in_place(L.data(), n, n)) return {jitter, attempt};
    jitter = jitter > 0 ? jitter * options.growth : 1e-12 * std::max(1.0, K.diagonal().mean());
  }
  throw NumericalError(
      detail::concat("the ", n, " x ", n,
                     " kernel matrix is not positive definite even with a diagonal jitter of ",
                     jitter / options.growth, " (", options.max_attempts, " attempts)"));
}

void inverse_from_cholesky_in_place(double* L, int n, int lda) {
  if (n == 0) return;
  int info = 0;
  dpotri_("L", &n, L, &lda, &info);
  ILOSA_DEMAND(info == 0);  // L came from a successful potrf: its diagonal is positive
}

void cholesky_solve_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L,
                             Eigen::Ref<Eigen::MatrixXd> B) {
  const int n = static_cast<int>(L.rows());
  const int nrhs = static_cast<int>(B.cols());
  if (n == 0 || nrhs == 0) return;
  const int lda = static_cast<int>(L.outerStride());
  const int ldb = static_cast<int>(B.outerStride());
  int info = 0;
  dpotrs_("L", &n, &nrhs, L.data(), &lda, B.data(), &ldb, &info);
  ILOSA_DEMAND(info == 0);
}

double log_determinant_from_cholesky(const Eigen::Ref<const Eigen::MatrixXd>& L) {
  return 2.0 * L.diagonal().array().log().sum();
}

void set_blas_threads(int threads) {
  require(threads >= 1, "BLAS threads must be >= 1, got ", threads);
  openblas_set_num_threads(threads);
}

std::string blas_description() { return openblas_get_config(); }  // "OpenBLAS 0.3.21 ..."

void symmetric_matrix_vector(const double* A, int n, int lda, const double* x, double* y) {
  if (n == 0) return;
  const double one = 1.0, zero = 0.0;
  const int inc = 1;
  dsymv_("L", &n, &one, A, &lda, x, &inc, &zero, y, &inc);
}

void multiply_transposed(double alpha, const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::MatrixXd>& B, double beta,
                         Eigen::Ref<Eigen::MatrixXd> C) {
  ILOSA_DEMAND(A.cols() == B.cols() && C.rows() == A.rows() && C.cols() == B.rows());
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(B.rows());
  const int k = static_cast<int>(A.cols());
  if (m == 0 || n == 0) return;
  const int lda = static_cast<int>(std::max<Eigen::Index>(1, A.outerStride()));
  const int ldb = static_cast<int>(std::max<Eigen::Index>(1, B.outerStride()));
  const int ldc = static_cast<int>(std::max<Eigen::Index>(1, C.outerStride()));
  dgemm_("N", "T", &m, &n, &k, &alpha, A.data(), &lda, B.data(), &ldb, &beta, C.data(), &ldc);
}

void lower_triangular_solve_in_place(const Eigen::Ref<const Eigen::MatrixXd>& L,
                                     Eigen::Ref<Eigen::MatrixXd> B) {
  ILOSA_DEMAND(L.rows() == L.cols() && B.rows() == L.rows());
  const int m = static_cast<int>(B.rows()), n = static_cast<int>(B.cols());
  if (m == 0 || n == 0) return;
  const double one = 1.0;
  const int lda = static_cast<int>(L.outerStride()), ldb = static_cast<int>(B.outerStride());
  dtrsm_("L", "L", "N", "N", &m, &n, &one, L.data(), &lda, B.data(), &ldb);
}

void symmetric_rank_update(const Eigen::Ref<const Eigen::MatrixXd>& A,
                           Eigen::Ref<Eigen::MatrixXd> C) {
  ILOSA_DEMAND(C.rows() == C.cols() && C.rows() == A.rows());
  const int n = static_cast<int>(A.rows()), k = static_cast<int>(A.cols());
  if (n == 0 || k == 0) return;
  const double one = 1.0;
  const int lda = static_cast<int>(A.outerStride()), ldc = static_cast<int>(C.outerStride());
  dsyrk_("L", "N", &n, &k, &one, A.data(), &lda, &one, C.data(), &ldc);
}

}  // namespace ilosa::gp
