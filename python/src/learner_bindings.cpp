// ilosa.Learner: the ILoSA learner (train, command, correct, save/load, replay) with the model
// files of the command line (`ilosa train`, `ilosa replay`).
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "array_input.hpp"
#include "bindings.hpp"
#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "json_bridge.hpp"
#include "learners/config_io.hpp"
#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"
#include "learners/model_file.hpp"
#include "learners/replay.hpp"
#include "timing.hpp"

namespace py = pybind11;
using ilosa::learners::Command;
using ilosa::learners::IlosaLearner;

namespace ilosa::python {
namespace {

const std::vector<std::string> kDemoColumns{"t", "x", "y", "z", "qw", "qx", "qy", "qz", "gripper"};
const std::vector<std::string> kEventColumns{"t", "x", "y", "z", "ux", "uy", "uz", "goal"};

struct LearnerObject {
  explicit LearnerObject(std::unique_ptr<IlosaLearner> l) : learner(std::move(l)) {}
  std::unique_ptr<IlosaLearner> learner;
  Command command;  // workspace of command()
  // The robot's orientation when command() is given none: the last commanded one, starting at
  // the first database sample's (as `ilosa replay` does).
  Eigen::Vector4d orientation = Eigen::Vector4d(1, 0, 0, 0);
  bool orientation_known = false;
  Eigen::VectorXd x_buffer, q_buffer, u_buffer;
  std::mutex mutex;  // a train() runs without the GIL

  void require_trained() const {
    require(learner->trained(), "Learner: not trained yet; call train(demonstrations) first");
  }
  void reset_workspace() {
    command = learner->make_command();
    orientation_known = false;
  }
};

learners::LearnerConfig config_argument(py::handle config, const std::string& preset) {
  learners::LearnerConfig base = learners::learner_preset(preset);
  if (config.is_none()) return base;
  if (is_path(config)) {
    const auto text = path_argument(config, "config");
    // A YAML/JSON file of fields over `preset`, else a preset name (the error lists them).
    if (std::filesystem::exists(text)) return learners::read_config_file(text, base);
    return learners::learner_preset(text);
  }
  if (py::isinstance<py::dict>(config))
    return learners::config_from_json(to_json(config, "config"), base);
  value_error("config: expected None, a preset name, a config file path or a dict, got " +
              std::string(py::str(py::type::of(config).attr("__name__"))));
}

learners::Demonstration demonstration_argument(py::handle item, std::size_t index) {
  const std::string source = "demonstrations[" + std::to_string(index) + "]";
  if (is_path(item)) return learners::read_demonstration_csv(path_argument(item, source.c_str()));
  const MatrixInput table(item, source.c_str());
  const auto& m = table.matrix();
  if (m.cols() < 9) {
    value_error(source + ": expected columns t,x,y,z,qw,qx,qy,qz,gripper[,q1..qJ], got " +
                std::to_string(m.cols()) + " columns");
  }
  learners::Demonstration demo;
  demo.time_s = m.col(0);
  demo.positions_m = m.middleCols(1, 3);
  demo.orientations = m.middleCols(4, 4);
  demo.gripper_width_m = m.col(8);
  demo.joints_rad = m.rightCols(m.cols() - 9);
  for (Eigen::Index i = 0; i < demo.orientations.rows(); ++i) {
    const double norm = demo.orientations.row(i).norm();
    require(norm > 1e-9, source, ": quaternion of sample ", i, " is zero");
    demo.orientations.row(i) /= norm;
  }
  demo.validate(source);
  return demo;
}

std::vector<learners::Demonstration> demonstrations_argument(py::handle object) {
  std::vector<learners::Demonstration> demos;
  if (is_path(object) || py::isinstance<py::array>(object)) {
    demos.push_back(demonstration_argument(object, 0));
    return demos;
  }
  if (!py::isinstance<py::sequence>(object)) {
    value_error("demonstrations: expected a CSV path, an array or a list of them");
  }
  std::size_t i = 0;
  for (const auto item : py::reinterpret_borrow<py::sequence>(object)) {
    demos.push_back(demonstration_argument(item, i++));
  }
  if (demos.empty()) value_error("demonstrations: the list is empty");
  return demos;
}

CsvTable events_argument(py::handle object) {
  if (is_path(object)) return CsvTable::read(path_argument(object, "events"));
  if (py::isinstance<py::dict>(object)) {
    const auto dict = py::reinterpret_borrow<py::dict>(object);
    std::vector<Eigen::VectorXd> columns;
    for (const auto& name : kEventColumns) {
      if (!dict.contains(name)) value_error("events: missing column '" + name + "'");
      columns.push_back(vector_input(dict[py::str(name)], ("events['" + name + "']").c_str()));
      if (columns.back().size() != columns.front().size()) {
        value_error("events['" + name + "']: has " + std::to_string(columns.back().size()) +
                    " rows, events['t'] has " + std::to_string(columns.front().size()));
      }
    }
    Eigen::MatrixXd values(columns.front().size(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      values.col(static_cast<Eigen::Index>(c)) = columns[c];
    return CsvTable(kEventColumns, values);
  }
  const MatrixInput table(object, "events");
  if (table.matrix().cols() != 8) {
    value_error("events: expected 8 columns t,x,y,z,ux,uy,uz,goal, got " +
                std::to_string(table.matrix().cols()));
  }
  return CsvTable(kEventColumns, table.matrix());
}

py::dict table_to_dict(const CsvTable& table) {
  py::dict out;
  for (std::size_t c = 0; c < table.header().size(); ++c) {
    out[py::str(table.header()[c])] =
        to_numpy(Eigen::VectorXd(table.values().col(static_cast<Eigen::Index>(c))));
  }
  return out;
}

Command command(LearnerObject& self, py::handle x_object, py::handle orientation_object) {
  std::lock_guard<std::mutex> lock(self.mutex);
  self.require_trained();
  const auto x = point_input(x_object, "x", 3, self.x_buffer);
  require(x.allFinite(), "x: must be finite, got (", x(0), ", ", x(1), ", ", x(2), ")");
  if (!orientation_object.is_none()) {
    const auto q = point_input(orientation_object, "orientation", 4, self.q_buffer);
    const double norm = q.norm();
    require(std::isfinite(norm) && std::abs(norm - 1) < 1e-6,
            "orientation: must be a unit quaternion (w, x, y, z), got norm ", norm);
    self.orientation = q;
  } else if (!self.orientation_known) {
    self.orientation = self.learner->sample_orientation(0);
  }
  self.learner->command(x, self.orientation, self.command);
  self.orientation = self.command.orientation;
  self.orientation_known = true;
  return self.command;
}

py::dict correct(LearnerObject& self, py::handle x_object, py::handle u_object, bool goal) {
  std::lock_guard<std::mutex> lock(self.mutex);
  self.require_trained();
  const Eigen::Vector3d x = point_input(x_object, "x", 3, self.x_buffer);
  const Eigen::Vector3d u = point_input(u_object, "u", 3, self.u_buffer);
  require(x.allFinite(), "x: must be finite, got (", x(0), ", ", x(1), ", ", x(2), ")");
  require(u.allFinite() && (u.array().abs() <= 1).all(), "u: the input must be in [-1, 1], got (",
          u(0), ", ", u(1), ", ", u(2), ")");
  const auto result = self.learner->correct(x, u, goal);
  py::dict d;
  d["feedback"] = result.feedback;
  d["added_point"] = result.added_point;
  d["modified_existing"] = result.modified_existing;
  d["attractor_increment"] = to_numpy(Eigen::VectorXd(result.increments.attractor_distance_m));
  d["stiffness_increment"] = to_numpy(Eigen::VectorXd(result.increments.stiffness_n_per_m));
  return d;
}

void bind_command(py::module_& m) {
  py::class_<Command>(m, "Command",
                      "What the learner sends to the impedance controller at one step (SI units)")
      .def_readonly("attractor_position", &Command::attractor_position_m, "x + Delta x (m)")
      .def_readonly("attractor_distance", &Command::attractor_distance_m,
                    "Delta x after the force split (m)")
      .def_readonly("orientation", &Command::orientation, "(w, x, y, z), slerped")
      .def_readonly("stiffness", &Command::stiffness_n_per_m,
                    "translational stiffness after Eq. 7 (N/m)")
      .def_readonly("rotational_stiffness", &Command::rotational_stiffness_nm_per_rad,
                    "Nm/rad, scaled like the stiffness")
      .def_readonly("nullspace_configuration", &Command::nullspace_configuration_rad,
                    "joint configuration of the null-space GP (rad; empty without one)")
      .def_readonly("nullspace_stiffness", &Command::nullspace_stiffness_nm_per_rad, "Nm/rad")
      .def_readonly("gripper_width", &Command::gripper_width_m, "of the most correlated sample (m)")
      .def_readonly("variance", &Command::variance, "noisy variance Sigma(x) of the attractor GP")
      .def_readonly("prior_variance", &Command::prior_variance, "Sigma_max")
      .def_readonly("stabilizing_force", &Command::stabilizing_force_n, "f_stable, Eq. 6 (N)")
      .def_readonly("predicted_attractor_distance", &Command::predicted_attractor_distance_m,
                    "clipped GP mean of Delta x before the force split (m)")
      .def_readonly("predicted_stiffness_increment",
                    &Command::predicted_stiffness_increment_n_per_m, "clipped Delta K (N/m)")
      .def_readonly("most_correlated_sample", &Command::most_correlated_sample,
                    "database index of argmax_j k(xi_j, x)")
      .def("__repr__", [](const Command& c) {
        return "ilosa.Command(attractor_distance=[" + std::to_string(c.attractor_distance_m(0)) +
               ", " + std::to_string(c.attractor_distance_m(1)) + ", " +
               std::to_string(c.attractor_distance_m(2)) +
               "], variance=" + std::to_string(c.variance) + ")";
      });
}

}  // namespace

void bind_learner(py::module_& m) {
  bind_command(m);
  py::class_<LearnerObject>(
      m, "Learner",
      "The ILoSA learner: GP policies of the attractor distance and the stiffness, trained from "
      "demonstrations and corrected online.\n\n"
      "Learner(config=None, preset='default'): config is None, a preset name ('default', "
      "'reference'), a YAML/JSON config file or a dict of LearnerConfig fields (applied over "
      "`preset`); every error names the field.")
      .def(py::init([](py::handle config, const std::string& preset) {
             return std::make_unique<LearnerObject>(
                 std::make_unique<IlosaLearner>(config_argument(config, preset)));
           }),
           py::arg("config") = py::none(), py::arg("preset") = "default",
           "An untrained learner: config is None, a preset name, a YAML/JSON config file or a "
           "dict of LearnerConfig fields applied over `preset` ('default', 'reference'). A bad "
           "field raises ValueError naming it.")
      .def(
          "train",
          [](LearnerObject& self, py::handle demonstrations) {
            const auto demos = demonstrations_argument(demonstrations);
            learners::HyperparameterTrainingSummary summary;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(self.mutex);
              const auto data =
                  learners::build_training_set(demos, self.learner->config().resampling_step);
              summary = self.learner->train(data);
              self.reset_workspace();
            }
            py::dict d;
            d["optimized"] = summary.optimized;
            d["optimizer"] = summary.optimizer;
            d["log_marginal_likelihood"] = summary.log_marginal_likelihood;
            d["message"] = summary.message;
            d["samples"] = self.learner->size();
            d["kernel"] = self.learner->attractor_kernel().to_string();
            return d;
          },
          py::arg("demonstrations"),
          "Trains on demonstrations: CSV paths (columns t,x,y,z,qw,qx,qy,qz,gripper[,q1..qJ], as "
          "`ilosa train --demo`) or T x (9 + J) arrays with those columns, or a list of them. "
          "Returns the training summary. Runs without the GIL.")
      .def("command", &command, py::arg("x"), py::arg("orientation") = py::none(),
           "One control step at end-effector position x (3): attractor, stiffness, variance, "
           "stabilising force, ... as a Command. orientation is the robot's current quaternion "
           "(w, x, y, z); None: the last commanded one (first: the first sample's), as "
           "`ilosa replay` does.")
      .def(
          "_time_command",
          [](LearnerObject& self, py::handle x_object, py::handle q_object, int repeats) {
            std::lock_guard<std::mutex> lock(self.mutex);
            self.require_trained();
            const Eigen::Vector3d x = vector_input(x_object, "x", 3);
            const Eigen::Vector4d q = vector_input(q_object, "orientation", 4);
            return seconds_per_call(repeats, [&] { self.learner->command(x, q, self.command); });
          },
          py::arg("x"), py::arg("orientation"), py::arg("repeats"),
          "Benchmark support: seconds per C++ command() call (no Python in the loop).")
      .def("correct", &correct, py::arg("x"), py::arg("u"), py::arg("goal") = false,
           "Interprets the teleoperation input u in [-1, 1]^3 (and the goal button) at x and "
           "updates the databases (reuses the prediction of command() at the same x). Returns "
           "what it did: feedback, added_point, modified_existing and the increments.")
      .def(
          "save",
          [](LearnerObject& self, py::handle path) {
            const auto file = path_argument(path, "path");
            std::lock_guard<std::mutex> lock(self.mutex);
            self.require_trained();
            learners::save_model(*self.learner, file);
          },
          py::arg("path"), "Writes the model file (atomically), the format of `ilosa train`.")
      .def_static(
          "load",
          [](py::handle path) {
            auto object =
                std::make_unique<LearnerObject>(learners::load_model(path_argument(path, "path")));
            object->reset_workspace();
            return object;
          },
          py::arg("path"), "Reads and validates a model file (of `ilosa train` or save()).")
      .def(
          "replay",
          [](LearnerObject& self, py::handle events, py::object out) {
            const CsvTable table = events_argument(events);
            const std::string out_path = out.is_none() ? "" : path_argument(out, "out");
            CsvTable result;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(self.mutex);
              result = learners::replay_events(*self.learner, table);
              self.orientation_known = false;
            }
            if (!out_path.empty()) result.write(out_path, 12);
            return table_to_dict(result);
          },
          py::arg("events"), py::arg("out") = py::none(),
          "Runs the control loop over an event stream (a CSV path, a T x 8 array or a dict of "
          "columns t,x,y,z,ux,uy,uz,goal), as `ilosa replay`: a dict of columns "
          "t,ax,ay,az,kx,ky,kz,var,fx,fy,fz,n_data,modified; with out= also that CSV.")
      .def_property_readonly(
          "config",
          [](const LearnerObject& self) {
            return from_json(learners::config_to_json(self.learner->config()));
          },
          "The learner's configuration as a dict.")
      .def_property_readonly(
          "trained", [](const LearnerObject& self) { return self.learner->trained(); },
          "Whether the learner has been trained (or loaded).")
      .def_property_readonly(
          "size", [](const LearnerObject& self) { return self.learner->size(); },
          "N, the database size.")
      .def_property_readonly(
          "stabilizer_gain",
          [](const LearnerObject& self) { return self.learner->stabilizer_gain(); },
          "alpha of the stabilising prior.")
      .def_property_readonly(
          "has_nullspace", [](const LearnerObject& self) { return self.learner->has_nullspace(); },
          "Whether the learner has a null-space GP.")
      .def_property_readonly(
          "attractor_kernel",
          [](const LearnerObject& self) { return self.learner->attractor_kernel().clone(); },
          "The trained attractor kernel (a copy).")
      .def_property_readonly(
          "counters",
          [](const LearnerObject& self) {
            const auto& c = self.learner->counters();
            py::dict d;
            d["feedback_steps"] = c.feedback_steps;
            d["modifications"] = c.modifications;
            d["additions"] = c.additions;
            d["goal_labels"] = c.goal_labels;
            d["data_efficiency"] = c.data_efficiency();
            return d;
          },
          "Feedback bookkeeping: feedback_steps, modifications, additions, goal_labels, "
          "data_efficiency.")
      .def_property_readonly(
          "database",
          [](const LearnerObject& self) {
            const auto state = self.learner->state();
            py::dict d;
            d["positions"] = to_numpy(state.positions_m);
            d["attractor_targets"] = to_numpy(state.attractor_targets_m);
            d["stiffness_targets"] = to_numpy(state.stiffness_targets);
            d["orientations"] = to_numpy(state.orientations);
            d["gripper"] = to_numpy(state.gripper_width_m);
            return d;
          },
          "Copies of the databases: positions, attractor_targets, stiffness_targets, "
          "orientations, gripper.")
      .def(
          "to_dict",
          [](const LearnerObject& self) {
            self.require_trained();
            return from_json(learners::model_to_json(*self.learner));
          },
          "The model file's document as a dict.");
}

}  // namespace ilosa::python
