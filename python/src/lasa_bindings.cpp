// ilosa.lasa: one LASA shape end to end (`ilosa lasa --data`): the GP dynamical system, the
// reproductions from every demonstration's start, the metrics and the convergence maps.
// Positions and velocities cross the boundary in the file's length unit (LASA: mm), as the
// files and metrics.json have them.
#include <memory>

#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "common/errors.hpp"
#include "hyperopt/status.hpp"
#include "json_bridge.hpp"
#include "lasa/shape_run.hpp"

namespace py = pybind11;
using ilosa::lasa::ShapeRun;

namespace ilosa::python {
namespace {

const lasa::GpDynamicalSystem& system_of(const ShapeRun& run) {
  require(run.learned.has_value(), "lasa: the run has no learned system");
  return run.learned->system;
}

py::list positions_in_file_unit(const std::vector<Eigen::MatrixXd>& paths, double unit_m) {
  py::list out;
  for (const auto& p : paths) out.append(to_numpy(Eigen::MatrixXd(p / unit_m)));
  return out;
}

lasa::LasaConfig config_argument(py::handle config) {
  if (config.is_none()) return {};
  if (is_path(config)) return lasa::read_lasa_config(path_argument(config, "config"));
  if (py::isinstance<py::dict>(config)) {
    return lasa::parse_lasa_config(to_json(config, "config").dump(), "config");
  }
  value_error("config: expected None, a config file path or a dict, got " +
              std::string(py::str(py::type::of(config).attr("__name__"))));
}

}  // namespace

void bind_lasa(py::module_& m) {
  py::class_<ShapeRun>(m, "ShapeFit",
                       "A LASA shape's learned GP dynamical system, its reproductions and "
                       "metrics (lengths in the file's unit, LASA: mm).")
      .def_property_readonly(
          "name", [](const ShapeRun& r) { return r.shape.name; }, "The shape (the file's stem).")
      .def_property_readonly(
          "metrics", [](const ShapeRun& r) { return from_json(lasa::metrics_json(r)); },
          "metrics.json's content: DTW, SEA, Vrms, end error (means and per demonstration), "
          "fit time, convergence.")
      .def_property_readonly(
          "config", [](const ShapeRun& r) { return from_json(lasa::config_to_json(r.config)); },
          "The recipe used, as a dict.")
      .def_property_readonly(
          "demonstrations",
          [](const ShapeRun& r) {
            std::vector<Eigen::MatrixXd> paths;
            for (const auto& d : r.shape.demos) paths.push_back(d.position);
            return positions_in_file_unit(paths, r.shape.unit_m);
          },
          "The demonstrations' positions, T x 2 each.")
      .def_property_readonly(
          "reproductions",
          [](const ShapeRun& r) {
            std::vector<Eigen::MatrixXd> paths;
            for (const auto& p : r.reproductions) paths.push_back(p.positions);
            return positions_in_file_unit(paths, r.shape.unit_m);
          },
          "The roll-outs from each demonstration's start, (steps + 1) x 2 each.")
      .def_property_readonly(
          "kernel", [](const ShapeRun& r) { return system_of(r).regressor().kernel().clone(); },
          "The trained kernel (on SI inputs: metres).")
      .def_property_readonly(
          "training",
          [](const ShapeRun& r) {
            const auto& t = r.learned->training;
            py::dict d;
            d["log_marginal_likelihood"] = t.log_marginal_likelihood;
            d["status"] = hyperopt::to_string(t.status);
            d["evaluations"] = t.evaluations;
            d["seconds"] = r.learned->fit_seconds;
            return d;
          },
          "The hyper-parameter search: LML, status, evaluations, seconds.")
      .def_property_readonly(
          "stabilizer_gain", [](const ShapeRun& r) { return system_of(r).stabilizer_gain(); },
          "alpha of the stabilising prior (0 without it).")
      .def(
          "velocity",
          [](const ShapeRun& r, py::handle X_object) {
            const MatrixInput X(X_object, "X");
            if (X.matrix().cols() != 2) {
              value_error("X: expected 2 columns (x, y), got " + std::to_string(X.matrix().cols()));
            }
            const auto& system = system_of(r);
            const double unit = r.shape.unit_m;
            Eigen::MatrixXd V(X.matrix().rows(), 2);
            for (Eigen::Index i = 0; i < V.rows(); ++i) {
              const Eigen::Vector2d x = X.matrix().row(i).transpose() * unit;
              V.row(i) = system.velocity(x, r.terms).transpose() / unit;
            }
            return to_numpy(V);
          },
          py::arg("X"),
          "The field the reproductions follow at the rows of X (N x 2, file unit): N x 2 "
          "velocities (file unit per second).")
      .def(
          "variance",
          [](const ShapeRun& r, py::handle X_object) {
            const MatrixInput X(X_object, "X");
            if (X.matrix().cols() != 2) {
              value_error("X: expected 2 columns (x, y), got " + std::to_string(X.matrix().cols()));
            }
            const auto& system = system_of(r);
            Eigen::VectorXd v(X.matrix().rows());
            for (Eigen::Index i = 0; i < v.size(); ++i) {
              v(i) = system.variance(X.matrix().row(i).transpose() * r.shape.unit_m);
            }
            return to_numpy(v);
          },
          py::arg("X"), "The GP's latent variance Sigma(x) at the rows of X (SI: (m/s)^2).")
      .def(
          "write",
          [](const ShapeRun& r, py::handle dir) {
            lasa::write_shape_outputs(r, path_argument(dir, "dir"));
          },
          py::arg("dir"),
          "Writes DIR/reproductions.csv, DIR/metrics.json (and the figures if config.figures), "
          "as `ilosa lasa --out DIR`.");

  m.def(
      "fit",
      [](py::handle shape, py::handle config, py::object out) {
        const std::string shape_csv = path_argument(shape, "shape_csv");
        const lasa::LasaConfig recipe = config_argument(config);
        const std::string dir = out.is_none() ? "" : path_argument(out, "out");
        py::gil_scoped_release release;
        auto run = std::make_unique<ShapeRun>(lasa::run_shape(shape_csv, recipe));
        if (!dir.empty()) lasa::write_shape_outputs(*run, dir);
        return run;
      },
      py::arg("shape_csv"), py::arg("config") = py::none(), py::arg("out") = py::none(),
      "Learns a LASA shape's GP dynamical system (data/lasa/*.csv; config: None, a YAML path or "
      "a dict of LasaConfig fields, docs/lasa.md), rolls it out from every demonstration's start "
      "and measures it; with out= also writes the files of `ilosa lasa`. Runs without the GIL.");
}

}  // namespace ilosa::python
