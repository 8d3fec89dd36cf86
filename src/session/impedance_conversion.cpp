#include "session/impedance_conversion.hpp"

namespace ilosa::session {

control::ImpedanceCommand to_impedance_command(const learners::Command& c,
                                               const control::ImpedanceCommand& previous) {
  control::ImpedanceCommand out = previous;
  out.p_WD = c.attractor_position_m;
  out.Q_WD =
      Eigen::Quaterniond(c.orientation(0), c.orientation(1), c.orientation(2), c.orientation(3))
          .normalized();
  out.stiffness.head<3>() = c.stiffness_n_per_m;
  out.stiffness.tail<3>().setConstant(c.rotational_stiffness_nm_per_rad);
  if (c.nullspace_configuration_rad.size() == control::kNumJoints) {
    out.q_ns_rad = c.nullspace_configuration_rad;
    out.k_ns_nm_per_rad = c.nullspace_stiffness_nm_per_rad;
  } else {
    out.k_ns_nm_per_rad = 0;
  }
  return out;
}

}  // namespace ilosa::session
