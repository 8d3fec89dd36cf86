#pragma once
// The learner's command as an impedance command for the controller.
#include "control/impedance_command.hpp"
#include "learners/ilosa_learner.hpp"

namespace ilosa::session {

/// Attractor, orientation, translational and rotational stiffness, and the null-space
/// reference (when the learner has a null-space GP) of `command`; the rest from `previous`.
control::ImpedanceCommand to_impedance_command(const learners::Command& command,
                                               const control::ImpedanceCommand& previous);

}  // namespace ilosa::session
