#pragma once
// The time series of one run, one row per policy tick of the interaction and evaluation phases
// (timeseries.csv): phase (1 interaction, 2 evaluation), episode (round or roll-out index),
// t (s, since the episode's start), q1…q7 (rad), TCP position x y z (m) and velocity vx vy vz
// (m/s), attractor ax ay az (m), stiffness kx ky kz (N/m), variance (the attractor GP's Σ),
// teleoperation input ux uy uz and goal (0/1), contact force fx fy fz (N, on the TCP, from the
// task) and disturbance force dx dy dz (N, the random pushes).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/csv_table.hpp"

namespace ilosa::experiments {

enum class Phase { kInteraction = 1, kEvaluation = 2 };

/// The column names, in order.
const std::vector<std::string>& timeseries_columns();

struct TimeseriesRow {
  Phase phase = Phase::kInteraction;
  int episode = 0;
  double time_s = 0;
  Eigen::Matrix<double, 7, 1> q_rad = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::Vector3d p_WE_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_WE_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d attractor_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d stiffness_n_per_m = Eigen::Vector3d::Zero();
  double variance = 0;
  Eigen::Vector3d input = Eigen::Vector3d::Zero();
  bool goal = false;
  Eigen::Vector3d contact_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_n = Eigen::Vector3d::Zero();
};

class TimeseriesRecorder {
 public:
  void add(const TimeseriesRow& row);
  Eigen::Index rows() const;
  /// The rows recorded so far as a table with timeseries_columns().
  CsvTable table() const;
  /// Rows of one phase and episode: [first, last) indices.
  std::pair<Eigen::Index, Eigen::Index> range(Phase phase, int episode) const;
  /// Column `name` over the rows [first, last), and several columns as a matrix.
  Eigen::VectorXd column(const std::string& name, Eigen::Index first, Eigen::Index last) const;
  Eigen::MatrixXd columns(const std::vector<std::string>& names, Eigen::Index first,
                          Eigen::Index last) const;

 private:
  std::vector<double> values_;  // row-major
};

}  // namespace ilosa::experiments
