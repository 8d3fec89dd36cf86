// Every kernel, leaf and composite, against the shared contract checker (finite differences of
// the θ- and input-gradients at random θ across the bounds, symmetric PSD grams, consistency).
#include <gtest/gtest.h>

#include "kernel_checker.hpp"
#include "kernels/kernel_registry.hpp"

namespace ilosa::kernels {
namespace {

struct ContractCase {
  std::string spec;
  int dimension;
};

class KernelContract : public ::testing::TestWithParam<ContractCase> {};

TEST_P(KernelContract, GradientsAndConsistencyHoldAcrossTheBounds) {
  auto kernel = make_kernel(GetParam().spec);
  ilosa::testing::check_kernel_contract(*kernel, GetParam().dimension, /*seed=*/20211001);
}

// Bounds keep length scales comparable to the data's spread ([-1, 1]) so that every kernel is
// exercised where it is neither 0 nor 1 everywhere; the wendland support covers part of the data.
INSTANTIATE_TEST_SUITE_P(
    AllKernels, KernelContract,
    ::testing::Values(
        ContractCase{"rbf(iso,length_scale=0.5,bounds=[0.2,3])", 3},
        ContractCase{"rbf(ard,length_scale=0.5,bounds=[0.2,3])", 3},
        ContractCase{"matern32(ard,length_scale=0.5,bounds=[0.2,3])", 3},
        ContractCase{"matern32(iso,length_scale=0.5,bounds=[0.2,3])", 2},
        ContractCase{"matern52(ard,length_scale=0.5,bounds=[0.2,3])", 3},
        ContractCase{"rq(ard,length_scale=0.5,bounds=[0.2,3],alpha=1,alpha_bounds=[0.1,10])", 3},
        ContractCase{"rq(iso,length_scale=0.5,bounds=[0.2,3],alpha=2,alpha_bounds=[0.1,10])", 2},
        ContractCase{"wendland(ard,length_scale=1,bounds=[0.8,3])", 3},
        ContractCase{"wendland(iso,length_scale=1,bounds=[0.8,3])", 2},
        ContractCase{"const(value=1,bounds=[0.1,10])", 3},
        ContractCase{"white(noise=0.1,bounds=[0.01,1])", 3},
        ContractCase{"const(value=1,bounds=[0.1,10])*rbf(ard,length_scale=0.5,bounds=[0.2,3])"
                     "+white(noise=0.01,bounds=[0.001,0.1])",
                     3},
        ContractCase{"ilosa", 3}, ContractCase{"ilosa-2022", 3},
        ContractCase{"const*matern32(ard,bounds=[0.2,3])+white(noise=0.01,bounds=[0.001,1])", 2},
        ContractCase{"(rbf(bounds=[0.2,3])+matern52(bounds=[0.2,3]))*(const(bounds=[0.5,2])+white("
                     "noise=0.1,bounds=[0.01,1]))",
                     3},
        ContractCase{"rbf(ard,bounds=[0.2,3])*rq(bounds=[0.2,3],alpha_bounds=[0.5,5])*white("
                     "noise=0.5,bounds=[0.1,1])",
                     2}));

}  // namespace
}  // namespace ilosa::kernels
