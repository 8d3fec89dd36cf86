// The extension module `ilosa._ilosa`; the package `ilosa` (python/ilosa/__init__.py) re-exports
// it. C++ errors become the Python exceptions a scikit-learn user expects: InvalidInput (bad
// input, the message names the field and the value) -> ValueError with the same message,
// NumericalError (e.g. a kernel matrix that cannot be factorised) -> ArithmeticError.
#include <pybind11/pybind11.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "common/errors.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_ilosa, module) {
  module.doc() =
      "ILoSA-C++ from Python: kernels, Gaussian processes, the ILoSA learner, experiments and "
      "the LASA benchmark, at the C++ core's speed.";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ilosa::InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ilosa::NumericalError& e) {
      PyErr_SetString(PyExc_ArithmeticError, e.what());
    }
  });
  module.def(
      "_maps_in_place",
      [](py::handle array) { return ilosa::python::MatrixInput(array, "X", true).mapped(); },
      py::arg("array"),
      "Test support: whether the C++ core reads this array in place (no copy), as it does for a "
      "float64 Fortran-ordered 2-D array or a contiguous float64 1-D one.");
  auto kernels = module.def_submodule("kernels", "Covariance functions from spec strings.");
  ilosa::python::bind_kernels(kernels);
  ilosa::python::bind_gaussian_process(module);
  ilosa::python::bind_learner(module);
  auto experiments = module.def_submodule("experiments", "Experiment configs run in simulation.");
  ilosa::python::bind_experiments(experiments);
  auto lasa = module.def_submodule("lasa", "The LASA handwriting benchmark.");
  ilosa::python::bind_lasa(lasa);
}
