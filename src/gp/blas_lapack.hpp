#pragma once
// The Fortran BLAS / LAPACK entry points the gp layer calls directly (Debian links OpenBLAS's
// libblas / liblapack), declared once. Eigen's products are used where they are as fast; these
// are the ones where a triangular or symmetric routine, or packed-free in-place work, pays.
// Column-major, all arguments by pointer, as the Fortran ABI wants.

extern "C" {
// LAPACK: Cholesky factor, inverse from the factor, solves with the factor.
void dpotrf_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dpotri_(const char* uplo, const int* n, double* a, const int* lda, int* info);
void dpotrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             double* b, const int* ldb, int* info);
// BLAS level 3.
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc);
// BLAS level 2.
void dsymv_(const char* uplo, const int* n, const double* alpha, const double* a, const int* lda,
            const double* x, const int* incx, const double* beta, double* y, const int* incy);
void dtrsv_(const char* uplo, const char* trans, const char* diag, const int* n, const double* a,
            const int* lda, double* x, const int* incx);
// OpenBLAS extensions (thread count of its own pool; the build's configuration string).
void openblas_set_num_threads(int threads);
char* openblas_get_config(void);
}
