// SparseVfe::predict_point() runs inside the 1 kHz control loop: once sized, it must not touch
// the heap. Counts calls to malloc by interposing it in this executable (as
// predict_point_allocation_test.cpp does for the exact GP); skipped under AddressSanitizer.
#include <atomic>
#include <cstdlib>

#include <gtest/gtest.h>

#include "gp/compact_gp.hpp"
#include "gp/sparse_fitc.hpp"
#include "gp/sparse_vfe.hpp"
#include "kernels/kernel_registry.hpp"

#include "test_support/malloc_counter.hpp"

namespace ilosa::gp {
namespace {

TEST(SparseVfePredictPoint, AllocatesNothingInSteadyState) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(300, 3) * 0.3;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(300, 3) * 0.01;
  for (const std::string spec : {"ilosa", "const*matern32(ard)+white"}) {
    SparseVfeOptions options;
    options.inducing = 40;
    SparseVfe gp(options);
    gp.fit(*kernels::make_kernel(spec), X, Y);
    auto p = gp.make_point_prediction();
    const Eigen::Vector3d x(0.1, -0.05, 0.02);
    gp.predict_point(x, p);  // first call sizes the kernels' scratch
    const long before = malloc_calls.load();
    for (int i = 0; i < 100; ++i) gp.predict_point(x, p);
    EXPECT_EQ(malloc_calls.load() - before, 0) << spec;
    // The counter works: a fit allocates.
    gp.fit(*kernels::make_kernel(spec), X, Y);
    EXPECT_GT(malloc_calls.load() - before, 0);
  }
}

// An append within the reserved rows (no database growth) touches the heap neither.
TEST(SparseVfeAppend, AllocatesNothingWithinTheReservedRows) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(300, 3) * 0.3;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(300, 3) * 0.01;
  SparseVfeOptions options;
  options.inducing = 40;
  SparseVfe gp(options);
  gp.fit(*kernels::make_kernel("ilosa"), X, Y);
  const Eigen::Vector3d x(0.1, -0.05, 0.02), y(0.01, 0.0, -0.01);
  gp.append(x, y);  // grows the database to twice its rows and sizes the kernel's scratch
  const long before = malloc_calls.load();
  for (int i = 0; i < 100; ++i) gp.append(x, y);
  EXPECT_EQ(malloc_calls.load() - before, 0);
}

TEST(SparseFitcPredictPoint, AllocatesNothingInSteadyState) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(300, 3) * 0.3;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(300, 3) * 0.01;
  SparseFitcOptions options;
  options.inducing = 40;
  SparseFitc gp(options);
  gp.fit(*kernels::make_kernel("ilosa"), X, Y);
  auto p = gp.make_point_prediction();
  const Eigen::Vector3d x(0.1, -0.05, 0.02);
  gp.predict_point(x, p);
  const long before = malloc_calls.load();
  for (int i = 0; i < 100; ++i) gp.predict_point(x, p);
  EXPECT_EQ(malloc_calls.load() - before, 0);
  gp.fit(*kernels::make_kernel("ilosa"), X, Y);
  EXPECT_GT(malloc_calls.load() - before, 0);
}

TEST(CompactGpPredictPoint, AllocatesNothingInSteadyState) {
  if (ILOSA_UNDER_ASAN) GTEST_SKIP() << "malloc is AddressSanitizer's in this build";
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(300, 3) * 0.3;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Random(300, 3) * 0.01;
  CompactGp gp;
  gp.fit(*kernels::make_kernel("const*wendland(ard,length_scale=0.2)+white(noise=0.01)"), X, Y);
  auto p = gp.make_point_prediction();
  gp.predict_point(Eigen::Vector3d(0, 0, 0), p);  // sizes the neighbour workspace
  const long before = malloc_calls.load();
  for (int i = 0; i < 100; ++i) gp.predict_point(Eigen::Vector3d(0.001 * i, -0.05, 0.02), p);
  EXPECT_EQ(malloc_calls.load() - before, 0);
}

}  // namespace
}  // namespace ilosa::gp
