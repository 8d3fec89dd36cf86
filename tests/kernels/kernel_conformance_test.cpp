// Every kernel in the registry — the library's and any a user adds — and every preset runs the
// kernel contract (kernel_checker.hpp: θ- and input-gradients against central differences with
// kGradientTolerance, symmetric PSD grams on seeded random inputs, the evaluation paths
// agreeing) and the capability contract (support, length scales). The names come from the
// registry: a new kernel is tested without touching this file.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>

#include "common/errors.hpp"
#include "extending/cauchy_kernel.hpp"
#include "kernel_checker.hpp"
#include "kernels/composite_kernels.hpp"
#include "kernels/kernel_registry.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace ilosa::kernels {
namespace {

constexpr std::uint64_t kSeed = 20211001;

// Keeps every hyper-parameter comparable to the spread of the inputs ([-1, 1]), where no kernel
// is 0 or 1 everywhere: the contract is checked where it says something.
void narrow_bounds(Kernel& kernel) {
  std::set<std::string> groups;
  for (const auto& h : kernel.hyperparameters()) groups.insert(h.name.substr(0, h.name.find('[')));
  for (const auto& group : groups) kernel.set_bounds(group, 0.3, 3.0);
}

// The kernel `name` with its defaults, and with `ard` where it takes the flag.
std::vector<std::string> specs_of(const std::string& name) {
  std::vector<std::string> specs{name};
  try {
    make_kernel(name + "(ard)");
    specs.push_back(name + "(ard)");
  } catch (const InvalidInput&) {
  }
  return specs;
}

// A compact kernel is zero wherever one coordinate is a support radius apart or more; the
// length scales are one per term or one per input.
void check_capabilities(const Kernel& kernel, int dimension, std::mt19937_64& rng) {
  const KernelSupport support = kernel.support(dimension);
  std::vector<double> scales;
  kernel.append_length_scales(scales);
  for (const double l : scales) EXPECT_GT(l, 0) << kernel.to_string();
  if (support.kind != KernelSupport::Kind::kCompact) return;
  ASSERT_EQ(support.radii.size(), dimension) << kernel.to_string();
  const Eigen::MatrixXd X = ilosa::testing::random_inputs(20, dimension, rng);
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Eigen::VectorXd b = X.row(i).transpose();
    const int d = static_cast<int>(i % dimension);
    b(d) += support.radii(d) * 1.001;
    EXPECT_EQ(kernel.value(X.row(i).transpose(), b), 0.0) << kernel.to_string();
  }
}

// A kernel registered from outside the library (the install test's user kernel) is in the spec
// grammar, the help text and this suite like the library's own.
void register_user_kernel_once() {
  static const bool registered = [] {
    user_kernels::register_cauchy_kernel();
    return true;
  }();
  (void)registered;
}

TEST(KernelConformance, AUserKernelJoinsTheRegistry) {
  register_user_kernel_once();
  const auto names = kernel_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "cauchy"), names.end());
  EXPECT_EQ(make_kernel("const*cauchy(ard,length_scale=[0.1,0.2])+white")->to_string(),
            make_kernel(make_kernel("const*cauchy(ard,length_scale=[0.1,0.2])+white")->to_string())
                ->to_string());
  EXPECT_NE(kernel_help().find("cauchy: "), std::string::npos);
  EXPECT_THROW(user_kernels::register_cauchy_kernel(), InvalidInput);  // the name is taken
  // Its capabilities come from its base class, not from a list of types: the exact GP's fused
  // objective recognises c · f(r²) + σ² with f the user's profile.
  auto scaled = make_kernel("const*cauchy(ard)+white");
  scaled->bind_input_dimension(2);
  const auto form = match_scaled_distance(*scaled);
  ASSERT_TRUE(form.has_value());
  EXPECT_EQ(form->scale_index, 0);
  EXPECT_EQ(form->length_scale_index, 1);
  EXPECT_EQ(form->noise_index, 3);
  const KernelFactory rbf = [](KernelArguments&) { return make_kernel("rbf"); };
  EXPECT_THROW(register_kernel("ilosa", "a preset's name", rbf), InvalidInput);
}

TEST(KernelConformance, EveryRegisteredKernelMeetsTheContract) {
  register_user_kernel_once();
  ASSERT_FALSE(kernel_names().empty());
  for (const std::string& name : kernel_names()) {
    for (const std::string& spec : specs_of(name)) {
      for (const int dimension : {1, 2, 3}) {
        SCOPED_TRACE(spec + " in " + std::to_string(dimension) + "-D");
        auto kernel = make_kernel(spec);
        narrow_bounds(*kernel);
        ilosa::testing::check_kernel_contract(*kernel, dimension, kSeed);
        std::mt19937_64 rng(kSeed);
        check_capabilities(*kernel, dimension, rng);
        EXPECT_EQ(make_kernel(kernel->to_string())->to_string(), kernel->to_string());
      }
    }
  }
}

// Sums, products and parentheses over the registered kernels: each kernel is the left and the
// right operand of a sum and of a product, inside and outside parentheses (a*b+c, (a+b)*c,
// a*b*c over consecutive names), so that a new kernel is composed with the others too.
TEST(KernelConformance, EveryRegisteredKernelMeetsTheContractInCompositions) {
  register_user_kernel_once();
  const std::vector<std::string> names = kernel_names();
  ASSERT_GE(names.size(), 3u);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& a = names[i];
    const std::string& b = names[(i + 1) % names.size()];
    const std::string& c = names[(i + 2) % names.size()];
    for (const std::string& spec :
         {a + "*" + b + "+" + c, "(" + a + "+" + b + ")*" + c, a + "(ard)*" + b + "*" + c}) {
      for (const int dimension : {2, 3}) {
        SCOPED_TRACE(spec + " in " + std::to_string(dimension) + "-D");
        std::unique_ptr<Kernel> kernel;
        try {
          kernel = make_kernel(spec);
        } catch (const InvalidInput&) {
          kernel = make_kernel(a + "*" + b + "*" + c);  // `a` takes no ard flag
        }
        narrow_bounds(*kernel);
        ilosa::testing::check_kernel_contract(*kernel, dimension, kSeed);
        std::mt19937_64 rng(kSeed);
        check_capabilities(*kernel, dimension, rng);
        EXPECT_EQ(make_kernel(kernel->to_string())->to_string(), kernel->to_string());
      }
    }
  }
}

TEST(KernelConformance, EveryPresetMeetsTheContract) {
  for (const std::string& name : kernel_preset_names()) {
    SCOPED_TRACE(name);
    auto kernel = make_kernel(name);
    ilosa::testing::check_kernel_contract(*kernel, 3, kSeed);
    std::mt19937_64 rng(kSeed);
    check_capabilities(*kernel, 3, rng);
  }
}

// A clone of a composite owns its operands: changing or destroying the original leaves the
// clone's θ and values as they were (a copy sharing an operand fails here, or under ASan).
TEST(KernelConformance, ACloneOfACompositeIsDeepAndIndependent) {
  register_user_kernel_once();
  for (const std::string& name : kernel_names()) {
    SCOPED_TRACE(name);
    auto original = make_kernel("const*" + name + "+white");
    original->bind_input_dimension(2);
    const auto copy = original->clone();
    const auto* original_sum = dynamic_cast<const CompositeKernel*>(original.get());
    const auto* copy_sum = dynamic_cast<const CompositeKernel*>(copy.get());
    ASSERT_NE(original_sum, nullptr);
    ASSERT_NE(copy_sum, nullptr);
    EXPECT_NE(&copy_sum->left(), &original_sum->left());
    EXPECT_NE(&copy_sum->right(), &original_sum->right());
    const Eigen::VectorXd theta = copy->log_hyperparameters();
    const Eigen::Vector2d a(0.1, -0.2), b(0.3, 0.05);
    const double value = copy->value(a, b);

    const Eigen::VectorXd lowered = (original->log_hyperparameters().array() - 0.5)
                                        .matrix()
                                        .cwiseMax(original->log_lower_bounds());
    original->set_log_hyperparameters(lowered);
    original.reset();
    EXPECT_EQ(copy->log_hyperparameters(), theta);
    EXPECT_EQ(copy->value(a, b), value);
  }
}

TEST(KernelConformance, SupportCombinesThroughSumsAndProducts) {
  using Kind = KernelSupport::Kind;
  EXPECT_EQ(make_kernel("white")->support(2).kind, Kind::kDiagonal);
  EXPECT_EQ(make_kernel("rbf")->support(2).kind, Kind::kGlobal);
  const auto product = make_kernel("const*wendland(ard,length_scale=[0.2,0.4])+white")->support(2);
  ASSERT_EQ(product.kind, Kind::kCompact);
  EXPECT_EQ(product.radii, Eigen::Vector2d(0.2, 0.4));
  EXPECT_EQ(make_kernel("wendland+rbf")->support(2).kind, Kind::kGlobal);
  const auto narrowest =
      make_kernel("wendland(length_scale=0.5)*wendland(length_scale=0.3)")->support(2);
  EXPECT_EQ(narrowest.radii, Eigen::Vector2d::Constant(0.3));
  std::vector<double> scales;
  make_kernel("const*rbf(ard,length_scale=[0.1,0.2,0.3])+white")->append_length_scales(scales);
  EXPECT_EQ(scales, (std::vector<double>{0.1, 0.2, 0.3}));
}

}  // namespace
}  // namespace ilosa::kernels
