#pragma once
// Kernels cross the boundary as `ilosa.kernels.Kernel` objects (the C++ Kernel) or spec strings.
#include <memory>

#include <pybind11/pybind11.h>

#include "kernels/kernel.hpp"

namespace ilosa::python {

/// A new kernel from a spec string / preset name or a copy of an `ilosa.kernels.Kernel`;
/// ValueError naming `name` otherwise.
std::unique_ptr<kernels::Kernel> kernel_argument(pybind11::handle object, const char* name);

}  // namespace ilosa::python
