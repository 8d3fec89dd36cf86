// The parts of one sparse-vfe objective + gradient evaluation at N = 100 000, M = 256, each
// timed alone over the whole data in chunks of 512 rows on one thread (as SparseVfe does them),
// to see where the time goes. Fit pass: kernel cross matrix K_fu, whitening Aᵀ = K_fu L⁻ᵀ/σ
// (dtrsm from the right), A Aᵀ (dsyrk), w = A Y/σ. Gradient pass: K_fu again, α and β αᵀ, the
// M × M by M × N product C K_uf (dgemm), the contraction with ∂K_uf/∂θ. Part 7 is the whitening
// as the previous version did it (transpose copy, then dtrsm from the left), for comparison.
//
//   build/release/bench/gp/sparse_vfe_parts_bench
#include <benchmark/benchmark.h>

#include "gp/blas_lapack.hpp"
#include "gp/dense_cholesky.hpp"
#include "gp/large_buffers.hpp"
#include "gp/sparse_vfe.hpp"
#include "kernels/kernel_registry.hpp"
#include "trajectory.hpp"

namespace {

constexpr const char* kKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.0001,bounds=[0.0001,0.0005])";

struct Problem {
  Eigen::MatrixXd X, Y, Z, L, C, beta;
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
    C = Eigen::MatrixXd::Identity(m, m) * 1e-3;  // only the arithmetic matters here
    beta = Eigen::MatrixXd::Constant(m, Y.cols(), 1e-3);
  }
};

Problem& problem() {
  static Problem p(100000, 256);
  return p;
}

void BM_Part(benchmark::State& state) {
  ilosa::gp::retain_large_buffers();
  ilosa::gp::set_blas_threads(1);
  const int which = static_cast<int>(state.range(0));
  Problem& p = problem();
  const Eigen::Index n = p.X.rows(), m = p.Z.rows(), chunk = 512;
  Eigen::MatrixXd Kfu, At, AAt = Eigen::MatrixXd::Zero(m, m), w = Eigen::MatrixXd::Zero(m, 3);
  Eigen::MatrixXd W = Eigen::MatrixXd::Constant(m, chunk, 1e-3), alpha;
  Eigen::VectorXd part(p.kernel->num_hyperparameters());
  const int mi = static_cast<int>(m);
  const double one = 1.0;
  // The inputs of the later parts, precomputed so that each part is timed alone.
  p.kernel->cross(p.X.topRows(chunk), p.Z, Kfu);
  At = Kfu;
  for (auto _ : state) {
    for (Eigen::Index start = 0; start < n; start += chunk) {
      const Eigen::Index rows = std::min(chunk, n - start);
      const int ri = static_cast<int>(rows);
      const auto Xc = p.X.middleRows(start, rows);
      const auto Yc = p.Y.middleRows(start, rows);
      const auto Kc = Kfu.topRows(rows);
      switch (which) {
        case 0:
          p.kernel->cross(Xc, p.Z, Kfu);
          break;
        case 1:
          At = Kfu;
          dtrsm_("R", "L", "T", "N", &ri, &mi, &one, p.L.data(), &mi, At.data(), &ri);
          break;
        case 2:
          dsyrk_("L", "T", &mi, &ri, &one, At.data(), &ri, &one, AAt.data(), &mi);
          break;
        case 3:
          w.noalias() += At.topRows(rows).transpose().lazyProduct(Yc);
          break;
        case 4:
          alpha = Yc;
          for (Eigen::Index j = 0; j < m; ++j) alpha.noalias() -= Kc.col(j) * p.beta.row(j);
          W.leftCols(rows).noalias() = p.beta * alpha.transpose();
          break;
        case 5:
          ilosa::gp::multiply_transposed(1.0, p.C, Kc, 1.0, W.leftCols(rows));
          break;
        case 6:
          p.kernel->contract_cross_gradients(p.Z, Xc, W.leftCols(rows), part);
          break;
        case 7: {
          Eigen::MatrixXd A = Kc.transpose();
          ilosa::gp::lower_triangular_solve_in_place(p.L, A);
          benchmark::DoNotOptimize(A.data());
          break;
        }
      }
    }
    benchmark::DoNotOptimize(AAt.data());
    benchmark::DoNotOptimize(w.data());
    benchmark::DoNotOptimize(W.data());
    benchmark::DoNotOptimize(part.data());
  }
}
BENCHMARK(BM_Part)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
