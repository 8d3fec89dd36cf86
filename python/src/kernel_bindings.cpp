// ilosa.kernels: spec strings, presets, K(A, B) with θ- and input-gradients, θ with names and
// bounds. θ is in log space as in scikit-learn (`theta`, `bounds`); natural values are in
// `hyperparameters`.
#include "kernel_bindings.hpp"

#include <pybind11/stl.h>

#include "array_input.hpp"
#include "common/errors.hpp"
#include "kernels/kernel_registry.hpp"

namespace py = pybind11;
using ilosa::kernels::Kernel;

namespace ilosa::python {

std::unique_ptr<Kernel> kernel_argument(py::handle object, const char* name) {
  if (py::isinstance<py::str>(object)) return kernels::make_kernel(object.cast<std::string>());
  if (py::isinstance<Kernel>(object)) return object.cast<const Kernel&>().clone();
  value_error(std::string(name) + ": expected a spec string or an ilosa.kernels.Kernel, got " +
              std::string(py::str(py::type::of(object).attr("__name__"))));
}

namespace {

/// Binds an ARD kernel to the inputs' dimension (idempotent; another D is a ValueError).
void bind_dimension(Kernel& kernel, Eigen::Index columns) {
  if (kernel.input_dimension() != columns) kernel.bind_input_dimension(static_cast<int>(columns));
}

py::object evaluate(Kernel& kernel, py::handle A_object, py::handle B_object, bool gradient) {
  const MatrixInput A(A_object, "X");
  bind_dimension(kernel, A.matrix().cols());
  Eigen::MatrixXd K;
  if (!B_object.is_none()) {
    if (gradient) value_error("eval_gradient: the gradient can only be evaluated when Y is None");
    const MatrixInput B(B_object, "Y");
    if (B.matrix().cols() != A.matrix().cols()) {
      value_error("Y: has " + std::to_string(B.matrix().cols()) + " columns, X has " +
                  std::to_string(A.matrix().cols()));
    }
    kernel.cross(A.matrix(), B.matrix(), K);
    return to_numpy(K);
  }
  kernel.gram(A.matrix(), K);
  if (!gradient) return to_numpy(K);
  std::vector<Eigen::MatrixXd> dK;
  kernel.gram_gradients(A.matrix(), dK);
  const auto n = K.rows();
  const auto t = static_cast<py::ssize_t>(dK.size());
  py::array_t<double> dK_array({n, n, static_cast<Eigen::Index>(t)});
  auto view = dK_array.mutable_unchecked<3>();
  for (py::ssize_t p = 0; p < t; ++p)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) view(i, j, p) = dK[p](i, j);
  return py::make_tuple(to_numpy(K), dK_array);
}

py::tuple gradient_x(Kernel& kernel, py::handle x_object, py::handle X_object) {
  const MatrixInput X(X_object, "X");
  bind_dimension(kernel, X.matrix().cols());
  const Eigen::VectorXd x = vector_input(x_object, "x", X.matrix().cols());
  Eigen::VectorXd k(X.matrix().rows());
  Eigen::MatrixXd dk(X.matrix().rows(), X.matrix().cols());
  Eigen::Ref<Eigen::MatrixXd> dk_ref(dk);
  kernel.cross_point(x, X.matrix(), k, &dk_ref);
  return py::make_tuple(to_numpy(k), to_numpy(dk));
}

py::list hyperparameter_list(const Kernel& kernel) {
  py::list out;
  for (const auto& p : kernel.hyperparameters()) {
    py::dict d;
    d["name"] = p.name;
    d["value"] = p.value;
    d["lower"] = p.lower;
    d["upper"] = p.upper;
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_kernels(py::module_& m) {
  py::class_<Kernel>(
      m, "Kernel",
      "A covariance function k(a, b) built from a spec string (docs/kernels.md).\n\n"
      "Call it like a scikit-learn kernel: K = kernel(X) (training covariance, white "
      "noise on the diagonal), K = kernel(X, Y) (cross covariance, no noise), "
      "K, dK = kernel(X, eval_gradient=True) with dK[:, :, i] = dK/dtheta_i. "
      "theta and bounds are in log space, as in scikit-learn. An ARD kernel takes "
      "its input dimension from the first inputs it sees.")
      .def("__call__", &evaluate, py::arg("X"), py::arg("Y") = py::none(),
           py::arg("eval_gradient") = false,
           "K(X, X) (with white noise) or K(X, Y) (without); with eval_gradient=True and "
           "Y=None also dK/dlog(theta) as an N x N x T array.")
      .def(
          "diag",
          [](Kernel& k, py::handle X_object) {
            const MatrixInput X(X_object, "X");
            bind_dimension(k, X.matrix().cols());
            return to_numpy(k.gram_diagonal(X.matrix()));
          },
          py::arg("X"), "The diagonal of K(X, X) (white noise included), without forming K.")
      .def("gradient_x", &gradient_x, py::arg("x"), py::arg("X"),
           "k(x, X_j) for every row j of X and its input gradient dk(x, X_j)/dx (N x D): the "
           "single-point path of the control loop. Returns (k, dk_dx).")
      .def_property(
          "theta", [](const Kernel& k) { return to_numpy(k.log_hyperparameters()); },
          [](Kernel& k, py::handle theta) {
            k.set_log_hyperparameters(vector_input(theta, "theta", k.num_hyperparameters()));
          },
          "log(theta), the optimised parameters, in the order of hyperparameters.")
      .def_property_readonly(
          "bounds",
          [](const Kernel& k) {
            Eigen::MatrixXd b(k.num_hyperparameters(), 2);
            b.col(0) = k.log_lower_bounds();
            b.col(1) = k.log_upper_bounds();
            return to_numpy(b);
          },
          "T x 2 array of the log-space bounds of theta.")
      .def_property_readonly("hyperparameters", &hyperparameter_list,
                             "A list of dicts: name, value (natural units), lower, upper.")
      .def_property_readonly(
          "names",
          [](const Kernel& k) {
            std::vector<std::string> names;
            for (const auto& p : k.hyperparameters()) names.push_back(p.name);
            return names;
          },
          "The hyper-parameter names, e.g. 'rbf.length_scale[1]'.")
      .def_property_readonly("n_dims", &Kernel::num_hyperparameters,
                             "How many hyper-parameters theta has.")
      .def_property_readonly("input_dimension", &Kernel::input_dimension,
                             "The bound input dimension D, or 0 if the kernel accepts any.")
      .def("bind_input_dimension", &Kernel::bind_input_dimension, py::arg("dimension"),
           "Fixes D (ARD length scales given once are broadcast to D).")
      .def(
          "set_bounds",
          [](Kernel& k, const std::string& group, double lower, double upper) {
            const int changed = k.set_bounds(group, lower, upper);
            if (changed == 0) {
              std::string names;
              for (const auto& p : k.hyperparameters()) names += " " + p.name;
              value_error("group: the kernel has no parameter group '" + group +
                          "'; its parameters are:" + names);
            }
            return changed;
          },
          py::arg("group"), py::arg("lower"), py::arg("upper"),
          "Sets the natural-unit bounds of a parameter group, e.g. 'rbf.length_scale'; returns "
          "how many parameters changed.")
      .def_property_readonly("prior_variance", &Kernel::prior_variance,
                             "k(x, x) of a new sample, without white noise.")
      .def_property_readonly("noise_variance", &Kernel::noise_variance,
                             "The white-noise variance an observation adds.")
      .def("clone", &Kernel::clone, "A deep copy.")
      .def("__copy__", [](const Kernel& k) { return k.clone(); })
      .def(
          "__deepcopy__", [](const Kernel& k, py::handle) { return k.clone(); }, py::arg("memo"))
      .def_property_readonly("spec", &Kernel::to_string,
                             "A spec string that parses back to this kernel, values and bounds "
                             "included.")
      .def("__str__", &Kernel::to_string)
      .def("__repr__",
           [](const Kernel& k) { return "ilosa.kernels.parse('" + k.to_string() + "')"; })
      .def(py::pickle([](const Kernel& k) { return k.to_string(); },
                      [](const std::string& spec) { return kernels::make_kernel(spec); }));

  m.def("parse", &kernels::make_kernel, py::arg("spec"),
        "A kernel from a spec string such as 'const*rbf(ard)+white' or a preset name such as "
        "'ilosa'. A bad spec raises ValueError with the position.");
  m.def("names", &kernels::kernel_names, "The names of the kernel kinds (rbf, matern32, ...).");
  m.def("presets", &kernels::kernel_preset_names, "The names of the kernel presets.");
  m.def("preset_spec", &kernels::kernel_preset_spec, py::arg("name"),
        "The spec string a preset stands for.");
}

}  // namespace ilosa::python
