// ilosa.experiments: an experiment config (a YAML file or a dict of the same document) run in
// simulation as `ilosa run` does, without the GIL.
#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "common/errors.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/runner.hpp"
#include "json_bridge.hpp"

namespace py = pybind11;

namespace ilosa::python {

void bind_experiments(py::module_& m) {
  m.def(
      "run",
      [](py::handle config, py::object seed, bool quick, py::object out, int jobs,
         bool return_runs) {
        experiments::ExperimentDefinition experiment;
        if (is_path(config)) {
          experiment = experiments::read_experiment(path_argument(config, "config"), quick);
        } else if (py::isinstance<py::dict>(config)) {
          experiment = experiments::parse_experiment(to_json(config, "config"), "config", quick);
        } else {
          value_error("config: expected a config file path or a dict, got " +
                      std::string(py::str(py::type::of(config).attr("__name__"))));
        }
        experiments::RunnerOptions options;
        options.out_dir = out.is_none() ? "out/" + experiment.name : path_argument(out, "out");
        if (!seed.is_none()) options.seed = seed.cast<std::uint64_t>();
        if (jobs < 1) value_error("jobs: must be >= 1, got " + std::to_string(jobs));
        options.jobs = jobs;
        experiments::ExperimentResult result;
        {
          py::gil_scoped_release release;
          result = experiments::run_experiment(experiment, options);
        }
        if (result.failed > 0) {
          std::string why;
          for (const auto& r : result.runs)
            if (!r.ok) why += "\n  " + r.id + ": " + r.error;
          const std::string message = std::to_string(result.failed) + " run(s) failed:" + why;
          // With warnings turned into errors, the warning is raised as the exception.
          if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) < 0) {
            throw py::error_already_set();
          }
        }
        py::object summary = from_json(result.summary.to_json());
        if (!return_runs) return summary;
        py::list runs;
        for (const auto& r : result.runs) runs.append(from_json(r.to_json()));
        return py::object(py::make_tuple(summary, runs));
      },
      py::arg("config"), py::arg("seed") = py::none(), py::arg("quick") = false,
      py::arg("out") = py::none(), py::arg("jobs") = 1, py::arg("return_runs") = false,
      "Runs an experiment config (a YAML path such as 'experiments/A-unplug.yaml' or a dict of "
      "the same document) as `ilosa run`: every variant and seed (or only `seed`), the quick "
      "patch with quick=True, on `jobs` threads, writing its files under `out` (default "
      "out/<name>). Returns the summary (summary.json) as a dict; with return_runs=True "
      "(summary, [metrics.json of each run]). Failed runs are reported as a RuntimeWarning. "
      "Runs without the GIL.");
}

}  // namespace ilosa::python
