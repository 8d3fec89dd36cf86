#pragma once
// One function per part of the module; module.cpp calls them in order (kernels first: the
// other parts take and return kernels).
#include <pybind11/pybind11.h>

namespace ilosa::python {

void bind_kernels(pybind11::module_& kernels);
void bind_gaussian_process(pybind11::module_& module);
void bind_learner(pybind11::module_& module);
void bind_experiments(pybind11::module_& experiments);
void bind_lasa(pybind11::module_& lasa);

}  // namespace ilosa::python
