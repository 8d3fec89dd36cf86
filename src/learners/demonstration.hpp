#pragma once
// Kinesthetic demonstrations and the training set built from them (Alg. 1 lines 1–6, §3).
//
// CSV columns `t,x,y,z,qw,qx,qy,qz,gripper` (s, m, unit quaternion, m); optional columns
// `q1 … qJ` (rad) add a joint configuration per sample for the null-space GP.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ilosa::learners {

struct Demonstration {
  Eigen::VectorXd time_s;           ///< T, strictly increasing
  Eigen::MatrixXd positions_m;      ///< T × 3
  Eigen::MatrixXd orientations;     ///< T × 4 unit quaternions (w, x, y, z)
  Eigen::VectorXd gripper_width_m;  ///< T
  Eigen::MatrixXd joints_rad;       ///< T × J, or empty (0 columns) without null-space data
  /// Throws InvalidInput naming `source` and the offending sample.
  void validate(const std::string& source = "demonstration") const;
};

/// Reads a demonstration CSV; quaternions are normalised (a zero quaternion is an error).
Demonstration read_demonstration_csv(const std::string& path);

/// The databases of the learner: attractor GP and stiffness GP share the inputs.
struct TrainingSet {
  Eigen::MatrixXd positions_m;            ///< N × 3 (ξ)
  Eigen::MatrixXd attractor_targets_m;    ///< N × 3, Δx_d(x_t) = x_{t+s} − x_t
  Eigen::MatrixXd stiffness_targets;      ///< N × 3, ΔK targets over K_mean (start at 0)
  Eigen::MatrixXd orientations;           ///< N × 4 (w, x, y, z)
  Eigen::VectorXd gripper_width_m;        ///< N
  Eigen::MatrixXd nullspace_positions_m;  ///< M × 3, empty without joint data
  Eigen::MatrixXd nullspace_joints_rad;   ///< M × J
};

/// Concatenates the demonstrations; the last s samples of each point to its final sample.
/// Every demonstration needs more than s samples; joint data must be on all or none of them.
TrainingSet build_training_set(const std::vector<Demonstration>& demonstrations,
                               int resampling_step);

}  // namespace ilosa::learners
