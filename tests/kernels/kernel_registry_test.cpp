// The spec parser: round trips, presets, and errors that show the position and known names.
#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "kernels/kernel_registry.hpp"

namespace ilosa::kernels {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& spec) {
  try {
    make_kernel(spec);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(KernelRegistry, ToStringParsesBackToTheSameKernel) {
  for (const std::string spec :
       {"const*rbf(ard)+white", "ilosa", "(rbf+matern32)*const", "rq(alpha=0.3)*wendland(ard)",
        "matern52(ard,length_scale=[0.1,0.25,0.3333333333333333],bounds=[0.01,1])"}) {
    auto kernel = make_kernel(spec);
    kernel->bind_input_dimension(3);
    auto again = make_kernel(kernel->to_string());
    again->bind_input_dimension(3);
    EXPECT_EQ(again->to_string(), kernel->to_string()) << spec;
    EXPECT_EQ(again->log_hyperparameters(), kernel->log_hyperparameters()) << spec;
    EXPECT_EQ(again->log_lower_bounds(), kernel->log_lower_bounds()) << spec;
    Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 3), K1, K2;
    kernel->gram(X, K1);
    again->gram(X, K2);
    EXPECT_EQ(K1, K2) << spec;
  }
}

TEST(KernelRegistry, AValueAtItsBoundAfterTrainingStillParses) {
  // Training works in log θ: exp(log 0.04) is 0.04000000000000001, one ulp above the bound,
  // and a model saved at that optimum must load (found by the experiment runner's model files).
  auto kernel = make_kernel(
      "const(value=0.001,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.05,bounds=[0.025,0.1])");
  kernel->bind_input_dimension(3);
  Eigen::VectorXd log_theta = kernel->log_upper_bounds();
  kernel->set_log_hyperparameters(log_theta);
  auto again = make_kernel(kernel->to_string());
  again->bind_input_dimension(3);
  EXPECT_DOUBLE_EQ(again->hyperparameters()[0].value, 0.04);
  EXPECT_LE(again->hyperparameters()[0].value, 0.04);  // moved onto the bound, not beyond
  // Beyond round-off it is still an error naming the value.
  EXPECT_THROW(make_kernel("const(value=0.0401,bounds=[0.0005,0.04])"), InvalidInput);
  EXPECT_THROW(make_kernel("rbf(length_scale=0.0249,bounds=[0.025,0.1])"), InvalidInput);
}

TEST(KernelRegistry, IlosaPresetHasTheReferenceBoundsAndStart) {
  auto kernel = make_kernel("ilosa");
  kernel->bind_input_dimension(3);
  const auto params = kernel->hyperparameters();
  ASSERT_EQ(params.size(), 5u);
  EXPECT_EQ(params[0].name, "const.value");
  EXPECT_DOUBLE_EQ(params[0].value, 0.01);
  EXPECT_DOUBLE_EQ(params[0].lower, 5e-4);
  EXPECT_DOUBLE_EQ(params[0].upper, 0.04);
  EXPECT_EQ(params[2].name, "rbf.length_scale[1]");
  EXPECT_DOUBLE_EQ(params[2].value, 0.1);
  EXPECT_DOUBLE_EQ(params[2].lower, 0.025);
  EXPECT_DOUBLE_EQ(params[2].upper, 0.2);
  EXPECT_EQ(params[4].name, "white.noise");
  EXPECT_DOUBLE_EQ(params[4].value, 2.5e-4);
  EXPECT_DOUBLE_EQ(params[4].lower, 1e-4);
  EXPECT_DOUBLE_EQ(params[4].upper, 5e-4);
}

TEST(KernelRegistry, RepeatedLeavesGetDistinctParameterNames) {
  auto kernel = make_kernel("rbf+rbf");
  const auto params = kernel->hyperparameters();
  EXPECT_EQ(params[0].name, "rbf.length_scale");
  EXPECT_EQ(params[1].name, "rbf#2.length_scale");
}

TEST(KernelRegistry, UnknownNamesShowThePositionAndTheKnownNames) {
  const auto message = error_of("const*rfb+white");
  EXPECT_THAT(message, HasSubstr("unknown kernel 'rfb'"));
  EXPECT_THAT(message, HasSubstr("position 7"));
  EXPECT_THAT(message, HasSubstr("matern32"));
  EXPECT_THAT(message, HasSubstr("ilosa"));
}

TEST(KernelRegistry, MalformedSpecsAreRejectedWithAPosition) {
  EXPECT_THAT(error_of("const*"), HasSubstr("at position 7 (found the end of the spec)"));
  EXPECT_THAT(error_of("rbf(ard"), HasSubstr("expected ',' or ')'"));
  EXPECT_THAT(error_of("rbf ard"), HasSubstr("expected '+', '*' or the end"));
  EXPECT_THAT(error_of("(rbf+white"), HasSubstr("expected ')'"));
  EXPECT_THAT(error_of("rbf(length_scale=[0.1,)"), HasSubstr("expected a number"));
  EXPECT_THAT(error_of("rbf$"), HasSubstr("unexpected character '$' at position 4"));
  EXPECT_THAT(error_of(""), HasSubstr("expected a kernel name"));
}

TEST(KernelRegistry, BadValuesNameTheParameterAndTheValue) {
  EXPECT_THAT(error_of("rbf(length_scale=-0.1)"), HasSubstr("length_scale must be > 0, got -0.1"));
  EXPECT_THAT(error_of("rbf(length_scale=0)"), HasSubstr("length_scale must be > 0, got 0"));
  EXPECT_THAT(error_of("rbf(length_scale=5,bounds=[0.1,1])"), HasSubstr("outside its bounds"));
  EXPECT_THAT(error_of("rbf(bounds=[1,0.1])"), HasSubstr("0 < lower < upper"));
  EXPECT_THAT(error_of("white(noise=-1)"), HasSubstr("noise must be > 0, got -1"));
  EXPECT_THAT(error_of("rbf(lengthscale=1)"), HasSubstr("no parameter 'lengthscale'"));
  EXPECT_THAT(error_of("rbf(fast)"), HasSubstr("no option 'fast'"));
  EXPECT_THAT(error_of("rbf(length_scale=[1,2])"), HasSubstr("isotropic kernel takes one"));
  EXPECT_THAT(error_of("ilosa(ard)"), HasSubstr("takes no arguments"));
}

TEST(KernelRegistry, SetLogHyperparametersRejectsWrongSizesAndNonFiniteValues) {
  auto kernel = make_kernel("const*rbf");
  EXPECT_THROW(kernel->set_log_hyperparameters(Eigen::VectorXd::Zero(3)), InvalidInput);
  EXPECT_THROW(kernel->set_log_hyperparameters(Eigen::Vector2d(0, NAN)), InvalidInput);
}

TEST(KernelRegistry, SetBoundsChangesAGroupAndMovesValuesInside) {
  auto kernel = make_kernel("ilosa");
  kernel->bind_input_dimension(3);
  EXPECT_EQ(kernel->set_bounds("rbf.length_scale", 0.2, 0.5), 3);
  EXPECT_EQ(kernel->set_bounds("white.noise", 1e-6, 1e-5), 1);
  EXPECT_EQ(kernel->set_bounds("matern32.length_scale", 0.2, 0.5), 0);
  const auto params = kernel->hyperparameters();
  EXPECT_DOUBLE_EQ(params[1].lower, 0.2);
  EXPECT_DOUBLE_EQ(params[1].value, 0.2);  // 0.1 moved onto the new lower bound
  EXPECT_DOUBLE_EQ(params[4].value, 1e-5);
  EXPECT_THROW(kernel->set_bounds("const.value", 1, 0.5), InvalidInput);
  auto again = make_kernel(kernel->to_string());
  again->bind_input_dimension(3);
  EXPECT_EQ(again->log_upper_bounds(), kernel->log_upper_bounds());
}

TEST(KernelRegistry, ListsItsNamesSortedAndEachParses) {
  const auto names = kernel_names();
  EXPECT_FALSE(names.empty());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const auto& name : names) EXPECT_NO_THROW(make_kernel(name)) << name;
  for (const auto& name : kernel_preset_names())
    EXPECT_EQ(make_kernel(name)->to_string(), make_kernel(kernel_preset_spec(name))->to_string());
  EXPECT_THAT(kernel_preset_names(), ::testing::Contains("ilosa"));
}

TEST(KernelRegistry, RefusesSpecsBeyondItsLimitsWithoutExhaustingTheStack) {
  // Ten thousand nested parentheses overflowed the recursive parser's stack before the limit.
  const std::string deep = std::string(10000, '(') + "rbf" + std::string(10000, ')');
  EXPECT_THAT(error_of(deep), HasSubstr("longer than the limit of 4096"));
  const std::string nested = std::string(kMaxKernelSpecNesting + 1, '(') + "rbf" +
                             std::string(kMaxKernelSpecNesting + 1, ')');
  EXPECT_THAT(error_of(nested), HasSubstr("nested deeper than the limit of 16"));
  const std::string at_limit =
      std::string(kMaxKernelSpecNesting, '(') + "rbf" + std::string(kMaxKernelSpecNesting, ')');
  EXPECT_NO_THROW(make_kernel(at_limit));

  std::string many = "white";
  for (int i = 1; i < kMaxKernelSpecTerms; ++i) many += "+white";
  EXPECT_NO_THROW(make_kernel(many));
  EXPECT_THAT(error_of(many + "+white"), HasSubstr("more kernels than the limit of 64"));

  std::string list = "rbf(length_scale=[0.1";
  for (std::size_t i = 1; i <= kMaxKernelSpecValues; ++i) list += ",0.1";
  EXPECT_THAT(error_of(list + "])"), HasSubstr("more values in one list than the limit of 256"));
}

}  // namespace
}  // namespace ilosa::kernels
