#include "learners/demonstration.hpp"

#include <cmath>

#include "common/csv_table.hpp"
#include "common/errors.hpp"

namespace ilosa::learners {

void Demonstration::validate(const std::string& source) const {
  const Eigen::Index t = time_s.size();
  require(t > 0, source, ": no samples");
  require(positions_m.rows() == t && positions_m.cols() == 3, source, ": positions are ",
          positions_m.rows(), " x ", positions_m.cols(), ", expected ", t, " x 3");
  require(orientations.rows() == t && orientations.cols() == 4, source, ": orientations are ",
          orientations.rows(), " x ", orientations.cols(), ", expected ", t, " x 4");
  require(gripper_width_m.size() == t, source, ": ", gripper_width_m.size(), " gripper widths for ",
          t, " samples");
  require(joints_rad.cols() == 0 || joints_rad.rows() == t, source, ": ", joints_rad.rows(),
          " joint rows for ", t, " samples");
  for (Eigen::Index i = 0; i < t; ++i) {
    require(positions_m.row(i).allFinite() && orientations.row(i).allFinite() &&
                std::isfinite(gripper_width_m(i)) && std::isfinite(time_s(i)),
            source, ": sample ", i, " has a non-finite value");
    require(joints_rad.cols() == 0 || joints_rad.row(i).allFinite(), source, ": sample ", i,
            " has a non-finite joint value");
    require(std::abs(orientations.row(i).norm() - 1.0) < 1e-6, source, ": quaternion of sample ", i,
            " has norm ", orientations.row(i).norm(), ", expected 1");
    require(i == 0 || time_s(i) > time_s(i - 1), source, ": time must increase, sample ", i,
            " has t = ", time_s(i), " after ", time_s(i > 0 ? i - 1 : 0));
  }
}

Demonstration read_demonstration_csv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  Demonstration demo;
  demo.time_s = table.columns({"t"}).col(0);
  demo.positions_m = table.columns({"x", "y", "z"});
  demo.orientations = table.columns({"qw", "qx", "qy", "qz"});
  demo.gripper_width_m = table.columns({"gripper"}).col(0);
  std::vector<std::string> joint_columns;
  for (int j = 1;; ++j) {
    const std::string name = "q" + std::to_string(j);
    bool present = false;
    for (const auto& h : table.header()) present = present || h == name;
    if (!present) break;
    joint_columns.push_back(name);
  }
  demo.joints_rad =
      joint_columns.empty() ? Eigen::MatrixXd(table.rows(), 0) : table.columns(joint_columns);
  for (Eigen::Index i = 0; i < demo.orientations.rows(); ++i) {
    const double norm = demo.orientations.row(i).norm();
    require(norm > 1e-9, path, ": quaternion of sample ", i, " is zero");
    demo.orientations.row(i) /= norm;
  }
  demo.validate(path);
  return demo;
}

TrainingSet build_training_set(const std::vector<Demonstration>& demonstrations,
                               int resampling_step) {
  require(!demonstrations.empty(), "training set: no demonstrations");
  require(resampling_step >= 1, "training set: resampling_step must be >= 1, got ",
          resampling_step);
  const Eigen::Index s = resampling_step;
  Eigen::Index n = 0;
  const Eigen::Index joints = demonstrations.front().joints_rad.cols();
  for (std::size_t d = 0; d < demonstrations.size(); ++d) {
    const auto& demo = demonstrations[d];
    demo.validate("demonstration " + std::to_string(d));
    require(demo.time_s.size() > s, "demonstration ", d, " has ", demo.time_s.size(),
            " samples, needs more than the resampling step ", s);
    require(demo.joints_rad.cols() == joints, "demonstration ", d, " has ", demo.joints_rad.cols(),
            " joint columns, demonstration 0 has ", joints);
    n += demo.time_s.size();
  }
  TrainingSet set;
  set.positions_m.resize(n, 3);
  set.attractor_targets_m.resize(n, 3);
  set.stiffness_targets = Eigen::MatrixXd::Zero(n, 3);
  set.orientations.resize(n, 4);
  set.gripper_width_m.resize(n);
  set.nullspace_positions_m.resize(joints > 0 ? n : 0, 3);
  set.nullspace_joints_rad.resize(joints > 0 ? n : 0, joints);
  Eigen::Index row = 0;
  for (const auto& demo : demonstrations) {
    const Eigen::Index t = demo.time_s.size();
    const auto& p = demo.positions_m;
    set.positions_m.middleRows(row, t) = p;
    // x_{t+s} − x_t, and for the last s samples the way to the final sample.
    for (Eigen::Index i = 0; i < t; ++i)
      set.attractor_targets_m.row(row + i) = p.row(std::min(i + s, t - 1)) - p.row(i);
    set.orientations.middleRows(row, t) = demo.orientations;
    set.gripper_width_m.segment(row, t) = demo.gripper_width_m;
    if (joints > 0) {
      set.nullspace_positions_m.middleRows(row, t) = p;
      set.nullspace_joints_rad.middleRows(row, t) = demo.joints_rad;
    }
    row += t;
  }
  return set;
}

}  // namespace ilosa::learners
