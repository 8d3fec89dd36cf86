// ilosa.GaussianProcess: scikit-learn's GaussianProcessRegressor habits over the C++ regressors.
// Shapes follow scikit-learn 1.2: a 1-D y gives 1-D means; std is (M,) for one output and (M, P)
// for several (the same std per output); std and cov include the kernel's white noise, not alpha.
#include <mutex>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "common/errors.hpp"
#include "gaussian_process.hpp"
#include "hyperopt/status.hpp"
#include "kernel_bindings.hpp"
#include "timing.hpp"

namespace py = pybind11;

namespace ilosa::python {
namespace {

struct GaussianProcessObject : GaussianProcessModel {
  using GaussianProcessModel::GaussianProcessModel;
  bool vector_targets = false;
  gp::PointPrediction point;     // the predict_point workspace
  Eigen::VectorXd point_buffer;  // for inputs that are not float64 1-D arrays
};
using Object = GaussianProcessObject;

py::object targets_out(const Object& self, const Eigen::MatrixXd& Y) {
  if (self.vector_targets) return to_numpy(Eigen::VectorXd(Y.col(0)));
  return to_numpy(Y);
}

void fit(Object& self, py::handle X_object, py::handle Y_object, py::object optimizer, int restarts,
         std::uint64_t seed, int threads) {
  const MatrixInput X(X_object, "X");
  const MatrixInput Y(Y_object, "y", /*allow_vector=*/true);
  if (X.matrix().rows() != Y.matrix().rows()) {
    value_error("y: has " + std::to_string(Y.matrix().rows()) + " samples, X has " +
                std::to_string(X.matrix().rows()));
  }
  FitOptions options;
  if (!optimizer.is_none() && !py::isinstance<py::str>(optimizer)) {
    value_error("optimizer: expected a name ('nlopt-lbfgs', 'ceres-lbfgs') or None");
  }
  options.optimizer = optimizer.is_none() ? "none" : optimizer.cast<std::string>();
  options.restarts = restarts;
  options.seed = seed;
  options.threads = threads;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(self.mutex());
    self.fit(X.matrix(), Y.matrix(), options);
    self.point = self.regressor().make_point_prediction();
  }
  self.vector_targets = Y.was_vector();
}

py::object predict(const Object& self, py::handle X_object, bool return_std, bool return_cov) {
  if (return_std && return_cov) {
    value_error("return_std, return_cov: at most one of them can be requested");
  }
  const MatrixInput X(X_object, "X");
  gp::BatchPrediction prediction;
  Eigen::MatrixXd covariance;
  double noise = 0;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(self.mutex());
    const auto& gp = self.regressor();
    if (X.matrix().cols() != gp.input_dimension()) {
      throw InvalidInput("X: has " + std::to_string(X.matrix().cols()) +
                         " columns, the GP was fitted on " + std::to_string(gp.input_dimension()));
    }
    gp.predict(X.matrix(), prediction, false);
    noise = gp.kernel().noise_variance();
    if (return_cov) covariance = self.latent_covariance(X.matrix());
  }
  py::object mean = targets_out(self, prediction.mean);
  const auto P = prediction.mean.cols();
  if (return_std) {
    const Eigen::VectorXd std = (prediction.latent_variance.array() + noise).max(0.0).sqrt();
    if (P == 1) return py::make_tuple(mean, to_numpy(std));
    return py::make_tuple(mean, to_numpy(Eigen::MatrixXd(std.replicate(1, P))));
  }
  if (return_cov) {
    covariance.diagonal().array() += noise;
    if (P == 1) return py::make_tuple(mean, to_numpy(covariance));
    const auto M = covariance.rows();
    py::array_t<double> out({M, M, P});
    auto view = out.mutable_unchecked<3>();
    for (Eigen::Index i = 0; i < M; ++i)
      for (Eigen::Index j = 0; j < M; ++j)
        for (Eigen::Index p = 0; p < P; ++p) view(i, j, p) = covariance(i, j);
    return py::make_tuple(mean, out);
  }
  return mean;
}

py::object log_marginal_likelihood(const Object& self, py::handle theta, bool eval_gradient) {
  double lml = 0;
  Eigen::VectorXd gradient;
  if (theta.is_none()) {
    std::lock_guard<std::mutex> lock(self.mutex());
    lml = self.regressor().log_marginal_likelihood();
    if (eval_gradient) gradient = self.regressor().log_marginal_likelihood_gradient();
  } else {
    const Eigen::VectorXd log_theta =
        vector_input(theta, "theta", self.regressor().kernel().num_hyperparameters());
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(self.mutex());
    lml = self.log_marginal_likelihood_at(log_theta, eval_gradient ? &gradient : nullptr);
  }
  if (!eval_gradient) return py::float_(lml);
  return py::make_tuple(lml, to_numpy(gradient));
}

py::tuple predict_point(Object& self, py::handle x_object) {
  std::lock_guard<std::mutex> lock(self.mutex());
  const auto& gp = self.regressor();
  const auto x = point_input(x_object, "x", gp.input_dimension(), self.point_buffer);
  gp.predict_point(x, self.point);
  py::object mean = self.vector_targets ? py::object(py::float_(self.point.mean(0)))
                                        : py::object(to_numpy(self.point.mean));
  return py::make_tuple(mean, self.point.latent_variance + gp.kernel().noise_variance(),
                        to_numpy(self.point.variance_gradient));
}

void append(Object& self, py::handle x_object, py::handle y_object) {
  const auto& gp = self.regressor();
  const Eigen::VectorXd x = vector_input(x_object, "x", gp.input_dimension());
  const Eigen::VectorXd y = vector_input(y_object, "y", gp.output_dimension());
  std::lock_guard<std::mutex> lock(self.mutex());
  self.append(x, y);
}

py::dict training_summary(const Object& self) {
  const auto& t = self.training();
  py::dict d;
  d["optimized"] = t.kernel != nullptr;
  d["log_marginal_likelihood"] = t.log_marginal_likelihood;
  d["status"] = hyperopt::to_string(t.status);
  d["message"] = t.message;
  d["evaluations"] = t.evaluations;
  d["failed_evaluations"] = t.failed_evaluations;
  d["cached_evaluations"] = t.cached_evaluations;
  d["seconds"] = t.seconds;
  return d;
}

}  // namespace

void bind_gaussian_process(py::module_& m) {
  py::class_<Object>(m, "GaussianProcess",
                     "Gaussian-process regression with scikit-learn's habits over the C++ core.\n\n"
                     "GaussianProcess(kernel='ilosa', regressor='exact', inducing=256, alpha=1e-10)"
                     "\n  kernel: a spec string or preset (ilosa.kernels.parse) or a Kernel;\n"
                     "  regressor: 'exact', 'sparse-vfe', 'sparse-fitc' or 'compact';\n"
                     "  inducing: M inducing inputs of the sparse regressors;\n"
                     "  alpha: jitter added to the kernel matrix's diagonal (scikit-learn's alpha)."
                     "\nfit() trains theta by maximising the log marginal likelihood, then "
                     "conditions on the data; kernel_ is the fitted kernel.")
      .def(py::init(
               [](py::handle kernel, const std::string& regressor, long inducing, double alpha) {
                 return std::make_unique<Object>(kernel_argument(kernel, "kernel"), regressor,
                                                 inducing, alpha);
               }),
           py::arg("kernel") = "ilosa", py::arg("regressor") = "exact", py::arg("inducing") = 256,
           py::arg("alpha") = 1e-10,
           "An unfitted GP: kernel (a spec string, preset or Kernel), regressor ('exact', "
           "'sparse-vfe', 'sparse-fitc', 'compact'), inducing (M of the sparse regressors), "
           "alpha (the diagonal jitter). Bad values raise ValueError naming the argument.")
      .def(
          "fit",
          [](py::object self, py::handle X, py::handle y, py::object optimizer, int restarts,
             std::uint64_t seed, int threads) {
            fit(self.cast<Object&>(), X, y, std::move(optimizer), restarts, seed, threads);
            return self;
          },
          py::arg("X"), py::arg("y"), py::arg("optimizer") = "nlopt-lbfgs", py::arg("restarts") = 0,
          py::arg("seed") = 0, py::arg("threads") = 1,
          "Trains theta on (X, y) with the optimiser ('nlopt-lbfgs', 'ceres-lbfgs'; None or "
          "'none' keeps the kernel's theta) from the kernel's theta and `restarts` seeded "
          "log-uniform starts on `threads` threads (the result does not depend on threads), then "
          "conditions on the data. X: N x D, y: N or N x P. Returns self. Runs without the GIL.")
      .def("predict", &predict, py::arg("X"), py::arg("return_std") = false,
           py::arg("return_cov") = false,
           "The posterior mean at the rows of X; with return_std also the predictive standard "
           "deviation, with return_cov the covariance (exact regressor). Both include the "
           "kernel's white noise, as scikit-learn's.")
      .def("predict_point", &predict_point, py::arg("x"),
           "The control step at one point x (D): (mean, variance, variance_gradient) with the "
           "predictive variance of predict(return_std=True)**2 and the gradient of the latent "
           "variance dSigma/dx (D). Allocation-free in C++.")
      .def(
          "_time_predict_point",
          [](Object& self, py::handle x_object, int repeats) {
            std::lock_guard<std::mutex> lock(self.mutex());
            const auto& gp = self.regressor();
            const Eigen::VectorXd x = vector_input(x_object, "x", gp.input_dimension());
            return seconds_per_call(repeats, [&] { gp.predict_point(x, self.point); });
          },
          py::arg("x"), py::arg("repeats"),
          "Benchmark support: seconds per C++ predict_point call at x (no Python in the loop).")
      .def("log_marginal_likelihood", &log_marginal_likelihood, py::arg("theta") = py::none(),
           py::arg("eval_gradient") = false,
           "log p(y | X, theta) summed over the outputs, at the fitted theta (None) or at "
           "log-space theta; with eval_gradient=True also d/dlog(theta). For a sparse regressor "
           "the objective it trains (the VFE bound, the FITC evidence).")
      .def("append", &append, py::arg("x"), py::arg("y"),
           "Adds one sample (x: D, y: P) without refitting from scratch (theta is kept).")
      .def_property_readonly(
          "kernel", [](const Object& self) { return self.initial_kernel().clone(); },
          "The kernel as given (a copy), before fitting.")
      .def_property_readonly(
          "kernel_", [](const Object& self) { return self.regressor().kernel().clone(); },
          "The fitted kernel (a copy).")
      .def_property_readonly(
          "log_marginal_likelihood_value_",
          [](const Object& self) { return self.regressor().log_marginal_likelihood(); },
          "The log marginal likelihood at the fitted theta.")
      .def_property_readonly(
          "X_train_", [](const Object& self) { return to_numpy(self.regressor().inputs()); },
          "The training inputs (a copy, appended samples included).")
      .def_property_readonly(
          "y_train_",
          [](const Object& self) { return targets_out(self, self.regressor().targets()); },
          "The training targets (a copy).")
      .def_property_readonly(
          "n_features_in_", [](const Object& self) { return self.regressor().input_dimension(); },
          "D, the input dimension seen in fit.")
      .def_property_readonly(
          "inducing_inputs_", [](const Object& self) { return to_numpy(self.inducing_inputs()); },
          "The trained inducing inputs of a sparse regressor (M x D; empty otherwise).")
      .def_property_readonly("training_", &training_summary,
                             "What the hyper-parameter search did: status, evaluations, seconds.")
      .def_property_readonly("regressor", &Object::regressor_name, "The regressor's name.")
      .def_property_readonly("inducing", &Object::inducing, "M of the sparse regressors.")
      .def_property_readonly("alpha", &Object::alpha, "The diagonal jitter.")
      .def_property_readonly("fitted", &Object::fitted, "Whether fit() has been called.")
      .def("__repr__", [](const Object& self) {
        return "ilosa.GaussianProcess(kernel='" + self.initial_kernel().to_string() +
               "', regressor='" + self.regressor_name() + "')";
      });
}

}  // namespace ilosa::python
