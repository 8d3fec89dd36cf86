#pragma once
// Tests whose subject is a contact's geometry, a penetration bound or the speed limits push
// harder than the 50 N / 50 Nm at which the collision reflex stops the arm. They raise its
// thresholds out of reach, as a lab pressing that hard would configure them.
#include "control/simbody_panda.hpp"

namespace ilosa::testing {

inline void raise_collision_thresholds_out_of_reach(control::SimbodyPandaOptions& options) {
  options.collision_thresholds.cartesian_wrench.setConstant(1e4);
  options.collision_thresholds.joint_torque_nm.setConstant(1e4);
}

}  // namespace ilosa::testing
