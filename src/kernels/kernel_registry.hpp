#pragma once
// Builds kernels from spec strings such as
//     const*rbf(ard)+white
//     const(value=0.01,bounds=[5e-4,0.04])*matern32(ard,length_scale=[0.1,0.2],bounds=[0.01,1])
//     ilosa                       (a named preset, expanded to its spec)
// Grammar (whitespace ignored; `*` binds tighter than `+`):
//     sum     := product ('+' product)*
//     product := factor ('*' factor)*
//     factor  := NAME ['(' [arg (',' arg)*] ')'] | '(' sum ')'
//     arg     := NAME | NAME '=' value          value := NUMBER | '[' NUMBER (',' NUMBER)* ']'
// Kernel::to_string() returns a spec of this grammar that parses back to the same kernel.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "kernels/kernel.hpp"
#include "kernels/kernel_arguments.hpp"

namespace ilosa::kernels {

using KernelFactory = std::function<std::unique_ptr<Kernel>(KernelArguments&)>;

/// Limits on what one spec may ask for, checked while it is read: a spec arrives from the command
/// line, model files and configs, and without them a crafted spec (thousands of nested
/// parentheses, a sum of thousands of terms) would exhaust the stack or the time of every
/// kernel evaluation. They are far above any kernel a GP policy uses (the presets have 3 terms
/// and no parentheses).
inline constexpr std::size_t kMaxKernelSpecLength = 4096;  ///< characters
inline constexpr int kMaxKernelSpecNesting = 16;           ///< parentheses inside one another
inline constexpr int kMaxKernelSpecTerms = 64;             ///< kernel names in one spec
inline constexpr std::size_t kMaxKernelSpecValues = 256;   ///< numbers in one '[...]' list

/// Parses `spec`; throws InvalidInput with the position and, for an unknown name, the known
/// names; a spec beyond one of the limits above is refused with the limit in the message.
std::unique_ptr<Kernel> make_kernel(const std::string& spec);

/// The names of the registered kernels and presets, sorted.
std::vector<std::string> kernel_names();
std::vector<std::string> kernel_preset_names();
/// The spec a preset stands for; throws InvalidInput for an unknown preset.
std::string kernel_preset_spec(const std::string& name);

using KernelRegistry = Registry<std::unique_ptr<Kernel>(KernelArguments&)>;
/// The kernel kinds of the spec grammar (the presets are kept apart: kernel_preset_names()).
KernelRegistry& kernel_registry();
using KernelPresetRegistry = Registry<std::string()>;

/// Adds a kernel kind (for extensions outside this library, docs/extending.md); a name already
/// taken by a kernel or a preset is an error.
void register_kernel(const std::string& name, const std::string& description,
                     KernelFactory factory);

/// Every kernel and preset with its one-line description (the command line's help).
std::string kernel_help();

/// The ILoSA reference attractor kernel (the algorithm page, §2): C·RBF_ARD + White with
/// C ∈ [5e-4, 0.04] (0.04 = Δ_lim), ℓ ∈ [0.025, 0.2] m, σn² ∈ [1e-4, 5e-4]; start C = 0.01,
/// ℓ = 0.1, σn² = 2.5e-4.
inline constexpr const char* kIlosaPresetSpec =
    "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.2])"
    "+white(noise=0.00025,bounds=[0.0001,0.0005])";

}  // namespace ilosa::kernels
