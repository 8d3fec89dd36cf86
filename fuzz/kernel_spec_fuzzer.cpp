// The kernel spec parser: any bytes give a kernel or InvalidInput, and a kernel it gives prints
// a spec that parses back to the same kernel.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.hpp"
#include "kernels/kernel_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    auto kernel = ilosa::kernels::make_kernel(spec);
    kernel->bind_input_dimension(2);
    auto again = ilosa::kernels::make_kernel(kernel->to_string());
    again->bind_input_dimension(2);
    if (again->to_string() != kernel->to_string()) __builtin_trap();
  } catch (const ilosa::InvalidInput&) {
  }
  return 0;
}
