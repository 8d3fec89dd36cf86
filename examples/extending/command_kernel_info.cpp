// examples/extending/command_kernel_info.cpp: a subcommand of the `ilosa` program, `ilosa
// kernel-info`, which prints what a kernel spec parses to and what it tells the regressors:
//
//   ilosa kernel-info --kernel "const*rbf(ard)+white" --dimension 3 --regressor compact
//
// The file registers itself (ILOSA_REGISTER_COMMAND); dropped into apps/ilosa/ as
// command_kernel_info.cpp, the glob of apps/CMakeLists.txt builds it into the program. Every
// name an option takes is checked against its registry before any work, and the option's help
// lists the registry's names, so both follow what is registered.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "gp/regressor_registry.hpp"
#include "ilosa/command_registry.hpp"
#include "kernels/kernel_registry.hpp"
#include "kernels/scaled_distance_form.hpp"

namespace user_commands {
namespace {

struct KernelInfoArguments {
  std::string kernel = "ilosa";
  int dimension = 3;
  std::string regressor = "exact";
};

const char* support_name(ilosa::kernels::KernelSupport::Kind kind) {
  using Kind = ilosa::kernels::KernelSupport::Kind;
  return kind == Kind::kCompact ? "compact" : kind == Kind::kDiagonal ? "diagonal" : "global";
}

void run_kernel_info(const KernelInfoArguments& args) {
  ilosa::require(args.dimension >= 1 && args.dimension <= 64,
                 "--dimension: must be in [1, 64], got ", args.dimension);
  ilosa::gp::regressor_registry().require_known(args.regressor, "--regressor");
  auto kernel = ilosa::kernels::make_kernel(args.kernel);  // names the unknown kernel, if any
  kernel->bind_input_dimension(args.dimension);
  std::cout << "kernel: " << kernel->to_string() << "\n";
  for (const auto& p : kernel->hyperparameters())
    std::cout << "  " << p.name << " = " << p.value << " in [" << p.lower << ", " << p.upper
              << "]\n";
  std::cout << "support: " << support_name(kernel->support(args.dimension).kind) << "\n"
            << "fused exact-GP objective: "
            << (ilosa::kernels::match_scaled_distance(*kernel) ? "yes" : "no") << "\n";
  const auto capabilities = ilosa::gp::regressor_capabilities(args.regressor);
  std::cout << "regressor " << args.regressor << ": "
            << (capabilities.uses_inducing_inputs ? "inducing inputs" : "all samples") << "\n";
}

void add_kernel_info(CLI::App& app) {
  auto args = std::make_shared<KernelInfoArguments>();
  auto* cmd = app.add_subcommand("kernel-info", "Show what a kernel spec parses to");
  cmd->add_option("--kernel", args->kernel,
                  "kernel spec or preset\n" + ilosa::kernels::kernel_help())
      ->capture_default_str();
  cmd->add_option("--dimension", args->dimension, "input dimension D")->capture_default_str();
  cmd->add_option("--regressor", args->regressor,
                  "one of " + ilosa::join_names(ilosa::gp::regressor_names()))
      ->capture_default_str();
  cmd->callback([args] { run_kernel_info(*args); });
}

}  // namespace

ILOSA_REGISTER_COMMAND(add_kernel_info);

}  // namespace user_commands
