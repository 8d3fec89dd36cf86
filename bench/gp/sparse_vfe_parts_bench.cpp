// The parts of one sparse-vfe objective + gradient evaluation at N = 100 000, M = 256, each
// timed alone over the whole data in chunks (as the regressor does them), to see where the time
// goes: kernel cross matrix, whitening trsm, syrk, the gradient's M × M by M × N product, and
// the contraction with ∂K_uf/∂θ.
//
//   build/release/bench/gp/sparse_vfe_parts_bench
#include <benchmark/benchmark.h>

#include "gp/dense_cholesky.hpp"
#include "gp/large_buffers.hpp"
#include "gp/sparse_vfe.hpp"
#include "kernels/kernel_registry.hpp"
#include "trajectory.hpp"

extern "C" {
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dtrmm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dsyrk_(const char* uplo, const char* trans, const int* n, const int* k, const double* alpha,
            const double* a, const int* lda, const double* beta, double* c, const int* ldc);
}

namespace {

constexpr const char* kKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])";

struct Problem {
  Eigen::MatrixXd X, Y, Z, L, C;
  std::unique_ptr<ilosa::kernels::Kernel> kernel;
  Problem(int n, int m) {
    ilosa::bench::benchmark_trajectory(n, X, Y);
    kernel = ilosa::kernels::make_kernel(kKernel);
    kernel->bind_input_dimension(3);
    ilosa::gp::SparseVfeOptions o;
    o.inducing = m;
    ilosa::gp::SparseVfe gp(o);
    gp.fit(*kernel, X, Y);
    Z = gp.inducing_inputs();
    Eigen::MatrixXd Kuu;
    kernel->cross(Z, Z, Kuu);
    ilosa::gp::factorize_with_jitter(Kuu, {}, L);
    L.triangularView<Eigen::StrictlyUpper>().setZero();
    C = Eigen::MatrixXd::Identity(m, m) * 1e-3;
  }
};

Problem& problem() {
  static Problem p(100000, 256);
  return p;
}

// 0 kernel cross, 1 transpose + trsm, 2 syrk, 3 gemm C·K_uf, 4 contract_cross_gradients,
// 5 everything of the current objective in one loop (fit + gradient passes).
void BM_Part(benchmark::State& state) {
  ilosa::gp::retain_large_buffers();
  ilosa::gp::set_blas_threads(static_cast<int>(state.range(1)));
  const int which = static_cast<int>(state.range(0));
  Problem& p = problem();
  const Eigen::Index n = p.X.rows(), m = p.Z.rows(), chunk = state.range(2);
  Eigen::MatrixXd Kfu, A, AAt = Eigen::MatrixXd::Zero(m, m),
                          W = Eigen::MatrixXd::Constant(m, chunk, 1e-3);
  Eigen::MatrixXd Linv = p.L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(m, m));
  const int mi = static_cast<int>(m), bi = static_cast<int>(chunk);
  const double one = 1.0;
  Eigen::VectorXd part(p.kernel->num_hyperparameters());
  // Precomputed inputs of the later parts so that each is timed alone.
  p.kernel->cross(p.X.topRows(chunk), p.Z, Kfu);
  W.leftCols(chunk) = Kfu.transpose() * 1e-3;
  A = Kfu.transpose();
  for (auto _ : state) {
    for (Eigen::Index start = 0; start < n; start += chunk) {
      const Eigen::Index rows = std::min(chunk, n - start);
      if (which == 0) p.kernel->cross(p.X.middleRows(start, rows), p.Z, Kfu);
      if (which == 1) {
        A = Kfu.transpose();
        ilosa::gp::lower_triangular_solve_in_place(p.L, A);
      }
      if (which == 2) ilosa::gp::symmetric_rank_update(A, AAt);
      if (which == 3) ilosa::gp::multiply_transposed(1.0, p.C, Kfu, 0.0, W);
      if (which == 4)
        p.kernel->contract_cross_gradients(p.Z, p.X.middleRows(start, rows), W.leftCols(rows),
                                           part);
      if (which == 5) {
        A = Kfu;
        dtrsm_("R", "L", "T", "N", &bi, &mi, &one, p.L.data(), &mi, A.data(), &bi);
      }
      if (which == 6) {
        A = Kfu;
        dtrmm_("R", "L", "T", "N", &bi, &mi, &one, Linv.data(), &mi, A.data(), &bi);
      }
      if (which == 7) {
        dsyrk_("L", "T", &mi, &bi, &one, Kfu.data(), &bi, &one, AAt.data(), &mi);
      }
    }
    benchmark::DoNotOptimize(AAt.data());
    benchmark::DoNotOptimize(W.data());
    benchmark::DoNotOptimize(part.data());
  }
}
BENCHMARK(BM_Part)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7}, {1}, {512}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
