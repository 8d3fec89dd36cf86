#pragma once
// A LASA shape (docs/lasa.md): demonstrations of a 2-D motion ending at the goal (the origin),
// read from a CSV with the columns demo,t,x,y,vx,vy and converted to SI at load.
//
//   const auto shape = lasa::load_shape("data/lasa/Angle.csv", 1e-3);  // the file is in mm
//   const auto set = lasa::subsample(shape, 100, 10);                  // the authors' recipe
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ilosa::lasa {

/// One demonstration, in SI: t (s), positions (m), velocities (m/s), one sample per row.
struct Demonstration {
  Eigen::VectorXd t;
  Eigen::MatrixXd position;  ///< T × 2
  Eigen::MatrixXd velocity;  ///< T × 2
  /// The recorded sampling step, t[1] − t[0] (the roll-outs use it).
  double time_step() const { return t(1) - t(0); }
  double duration() const { return t(t.size() - 1) - t(0); }
};

struct Shape {
  std::string name;   ///< the file's stem, e.g. "Angle"
  double unit_m = 1;  ///< metres per length unit of the file (1e-3 for LASA's mm)
  std::vector<Demonstration> demos;
};

/// Reads a shape. Lengths are multiplied by `unit_m` (> 0). Throws InvalidInput naming the file
/// and the field for a missing column, a demonstration index that is not 0, 1, 2, … in
/// contiguous blocks, fewer than two samples, or times that do not increase.
Shape load_shape(const std::string& path, double unit_m);

/// Inputs (positions) and targets (velocities) of the GP dynamical system, N × 2 each.
struct TrainingSet {
  Eigen::MatrixXd X, Y;
};

/// Samples first, first + every, … of each demonstration, stacked in demonstration order.
/// InvalidInput if first < 0, every < 1 or no sample is left.
TrainingSet subsample(const Shape& shape, int first, int every);

}  // namespace ilosa::lasa
