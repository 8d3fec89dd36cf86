// The cross-covariance fast paths of the composite kernels (a constant operand handled as a
// number, the contraction and Σ W ∘ K from one pass, white noise skipped) against the generic
// route through whole matrices: K(A, B) and ∂K(A, B)/∂ log θ are the off-diagonal block of
// gram(·) and gram_gradients(·) of the stacked inputs [A; B] (rows of A and B are distinct
// samples there too, so white noise sits only on the diagonal blocks). Agreement to rounding:
// 1e-12 relative to Σ |W ∘ ∂K|, the size of the terms being summed.
#include <ostream>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "kernel_checker.hpp"
#include "kernels/kernel_registry.hpp"

namespace ilosa::kernels {
namespace {

constexpr double kRoundOff = 1e-12;

struct FastPathCase {
  std::string spec;
  int dimension;
};

void PrintTo(const FastPathCase& c, std::ostream* os) {
  *os << c.spec << " in " << c.dimension << "-D";
}

class KernelFastPath : public ::testing::TestWithParam<FastPathCase> {};

TEST_P(KernelFastPath, CrossAndContractionEqualTheGenericMatrices) {
  auto kernel = make_kernel(GetParam().spec);
  const int dims = GetParam().dimension;
  kernel->bind_input_dimension(dims);
  std::mt19937_64 rng(20261213);
  // Both loop orders of the distance kernels' contraction: over B's rows (|A| ≥ |B|) and, for
  // a short A, over A's rows.
  for (const auto& [rows_a, rows_b] : {std::pair{9, 6}, std::pair{6, 9}, std::pair{1, 5}}) {
    ilosa::testing::randomise_hyperparameters(*kernel, rng);
    const Eigen::MatrixXd A = ilosa::testing::random_inputs(rows_a, dims, rng);
    Eigen::MatrixXd B = ilosa::testing::random_inputs(rows_b, dims, rng);
    B.row(0) = A.row(0);  // two samples at one place: still no shared noise
    Eigen::MatrixXd stacked(A.rows() + B.rows(), dims);
    stacked << A, B;
    Eigen::MatrixXd W(A.rows(), B.rows());
    std::normal_distribution<double> normal;
    for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = normal(rng);

    Eigen::MatrixXd gram, K;
    kernel->gram(stacked, gram);
    kernel->cross(A, B, K);
    const Eigen::MatrixXd expected_K = gram.topRightCorner(A.rows(), B.rows());
    EXPECT_TRUE(ilosa::testing::MatricesNear(K, expected_K, 1e-300, kRoundOff))
        << kernel->to_string();

    std::vector<Eigen::MatrixXd> dK;
    kernel->gram_gradients(stacked, dK);
    Eigen::VectorXd fast(kernel->num_hyperparameters());
    kernel->contract_cross_gradients(A, B, W, fast);
    for (std::size_t i = 0; i < dK.size(); ++i) {
      const auto block = dK[i].topRightCorner(A.rows(), B.rows()).array();
      const double expected = (W.array() * block).sum();
      const double scale = (W.array() * block).abs().sum();
      EXPECT_NEAR(fast(static_cast<Eigen::Index>(i)), expected, kRoundOff * scale + 1e-300)
          << kernel->to_string() << " |A| = " << rows_a << " parameter "
          << kernel->hyperparameters()[i].name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Compositions, KernelFastPath,
    ::testing::Values(
        FastPathCase{"const(value=1,bounds=[0.1,10])*rbf(ard,length_scale=0.5,bounds=[0.2,3])", 3},
        FastPathCase{"ilosa", 3},
        FastPathCase{"const*matern32(ard,bounds=[0.2,3])+white(noise=0.01,bounds=[0.001,1])", 3},
        FastPathCase{"(rbf(bounds=[0.2,3])+matern52(bounds=[0.2,3]))*(const(bounds=[0.5,2])+white("
                     "noise=0.1,bounds=[0.01,1]))",
                     3},
        FastPathCase{"rq(ard,length_scale=0.5,bounds=[0.2,3],alpha=1,alpha_bounds=[0.1,10])", 3},
        FastPathCase{"const(bounds=[0.5,2])*rq(iso,bounds=[0.2,3],alpha_bounds=[0.5,5])+white("
                     "noise=0.1,bounds=[0.01,1])",
                     2},
        FastPathCase{"white(noise=0.1,bounds=[0.01,1])*const(bounds=[0.5,2])*rbf(bounds=[0.2,3])",
                     2},
        FastPathCase{"(const(bounds=[0.5,2])+white(noise=0.1,bounds=[0.01,1]))*const(bounds=[0.5,"
                     "2])+white(noise=0.1,bounds=[0.01,1])",
                     2},
        FastPathCase{"rbf(ard,bounds=[0.2,3])*matern32(bounds=[0.2,3])*const(bounds=[0.5,2])", 3},
        FastPathCase{"rbf(ard,bounds=[0.2,3])*rq(bounds=[0.2,3],alpha_bounds=[0.5,5])*white("
                     "noise=0.5,bounds=[0.1,1])",
                     2},
        FastPathCase{"wendland(ard,length_scale=1,bounds=[0.8,3])*const(bounds=[0.5,2])", 3}));

// The capability the fast paths ask (Kernel::constant_cross): one number s between distinct
// samples, and ∂s/∂ log θ, for const, white and their sums and products only.
TEST(KernelFastPath, ConstantCrossIsReportedForConstAndWhiteCompositionsOnly) {
  struct Case {
    const char* spec;
    double value;
    std::vector<double> gradient;
  };
  for (const Case& c : {Case{"const(value=2)", 2, {2}}, Case{"white(noise=0.5)", 0, {0}},
                        Case{"const(value=2)+white(noise=0.5)", 2, {2, 0}},
                        Case{"const(value=2)*const(value=3)", 6, {6, 6}},
                        Case{"(const(value=2)+white(noise=0.5))*const(value=3)", 6, {6, 0, 6}}}) {
    SCOPED_TRACE(c.spec);
    const auto kernel = make_kernel(c.spec);
    double value = -1;
    Eigen::VectorXd gradient = Eigen::VectorXd::Constant(kernel->num_hyperparameters(), -1);
    Eigen::Ref<Eigen::VectorXd> gradient_ref(gradient);
    ASSERT_TRUE(kernel->constant_cross(&value, &gradient_ref));
    EXPECT_EQ(value, c.value);
    EXPECT_EQ(gradient, Eigen::Map<const Eigen::VectorXd>(c.gradient.data(), c.gradient.size()));
  }
  for (const char* spec : {"rbf", "const*rbf", "rbf+white", "wendland*const"})
    EXPECT_FALSE(make_kernel(spec)->constant_cross(nullptr, nullptr)) << spec;
}

}  // namespace
}  // namespace ilosa::kernels
