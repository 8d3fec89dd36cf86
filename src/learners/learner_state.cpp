#include <cmath>
#include <utility>

#include "common/errors.hpp"
#include "learners/ilosa_learner.hpp"

namespace ilosa::learners {
namespace {

void require_shape(const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols,
                   const char* field) {
  require(m.rows() == rows && m.cols() == cols, "learner state: ", field, " is ", m.rows(), " x ",
          m.cols(), ", expected ", rows, " x ", cols);
  require(m.allFinite(), "learner state: ", field, " has a non-finite value");
}

}  // namespace

double LearnerCounters::data_efficiency() const {
  return feedback_steps > 0 ? static_cast<double>(modifications) / feedback_steps : 1.0;
}

double LearnerCounters::correction_data_efficiency() const {
  return corrections() > 0 ? static_cast<double>(modifications - goal_modifications) / corrections()
                           : 1.0;
}

double LearnerCounters::feedback_time_s(double control_rate_hz) const {
  return static_cast<double>(feedback_steps) / control_rate_hz;
}

void LearnerState::validate() const {
  require(!attractor_kernel_spec.empty(), "learner state: attractor_kernel_spec is empty");
  const Eigen::Index n = positions_m.rows();
  require(n > 0, "learner state: the database is empty");
  require_shape(positions_m, n, 3, "positions");
  require_shape(attractor_targets_m, n, 3, "attractor_targets");
  require_shape(stiffness_targets, n, 3, "stiffness_targets");
  require_shape(orientations, n, 4, "orientations");
  require(gripper_width_m.size() == n && gripper_width_m.allFinite(), "learner state: gripper has ",
          gripper_width_m.size(), " finite entries expected ", n);
  for (Eigen::Index i = 0; i < n; ++i)
    require(std::abs(orientations.row(i).norm() - 1) < 1e-6, "learner state: orientation ", i,
            " has norm ", orientations.row(i).norm(), ", expected 1");
  require(std::isfinite(stabilizer_gain) && stabilizer_gain >= 0,
          "learner state: stabilizer_gain must be finite and >= 0, got ", stabilizer_gain);
  if (!nullspace_kernel_spec.empty()) {
    const Eigen::Index m = nullspace_positions_m.rows();
    require(m > 0, "learner state: the null-space database is empty");
    require_shape(nullspace_positions_m, m, 3, "nullspace_positions");
    require(nullspace_joints_rad.cols() > 0, "learner state: nullspace_joints has no columns");
    require_shape(nullspace_joints_rad, m, nullspace_joints_rad.cols(), "nullspace_joints");
  } else {
    require(nullspace_positions_m.size() == 0 && nullspace_joints_rad.size() == 0,
            "learner state: null-space data without a null-space kernel");
  }
  for (const auto& [z, field] :
       {std::pair{&inducing_inputs_m, "inducing_inputs"},
        std::pair{&nullspace_inducing_inputs_m, "nullspace_inducing_inputs"}})
    if (z->size() > 0) require_shape(*z, z->rows(), 3, field);
  require(nullspace_kernel_spec.empty() ? nullspace_inducing_inputs_m.size() == 0 : true,
          "learner state: null-space inducing inputs without a null-space kernel");
  require(counters.feedback_steps >= 0 && counters.modifications >= 0 && counters.additions >= 0 &&
              counters.goal_labels >= 0 &&
              counters.modifications + counters.additions == counters.feedback_steps &&
              counters.goal_labels <= counters.feedback_steps,
          "learner state: inconsistent counters (feedback_steps ", counters.feedback_steps,
          ", modifications ", counters.modifications, ", additions ", counters.additions,
          ", goal_labels ", counters.goal_labels, ")");
}

}  // namespace ilosa::learners
