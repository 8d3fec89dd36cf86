#pragma once
// What a policy sends to the robot: the attractor pose, the diagonal Cartesian stiffness in the
// base frame and the null-space joint reference with its stiffness (as the TU Delft variable
// impedance controller takes /equilibrium_pose, /stiffness and /equilibrium_configuration).
// Names (p_WD, Q_WD), frames and units: docs/notation.md.
#include "control/types.hpp"

namespace ilosa::control {

struct ImpedanceCommand {
  /// Attractor position D in the base frame W (m).
  Eigen::Vector3d p_WD = Eigen::Vector3d(0.307, 0.0, 0.487);
  /// Attractor orientation in W (unit quaternion; normalised on validation).
  Eigen::Quaterniond Q_WD = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  /// Diagonal stiffness in W: [Kx, Ky, Kz] in N/m, then [Krx, Kry, Krz] in Nm/rad.
  Vector6d stiffness = (Vector6d() << 600, 600, 600, 30, 30, 30).finished();
  /// Null-space joint reference (rad) and its stiffness (Nm/rad); 0 switches the null space off.
  Vector7d q_ns_rad = (Vector7d() << 0, -0.785398163397448, 0, -2.35619449019234, 0,
                       1.5707963267949, 0.785398163397448)
                          .finished();
  double k_ns_nm_per_rad = 0.0;
};

/// Upper bounds a command's stiffness must respect (safety; beyond them a command is rejected).
struct StiffnessBounds {
  double max_translational_n_per_m = 5000.0;  ///< per axis
  double max_rotational_nm_per_rad = 300.0;   ///< per axis
  double max_null_space_nm_per_rad = 100.0;
};

/// Throws ilosa::InvalidInput naming the field and value if the command is not finite, the
/// quaternion is not of unit norm (±1e-3), or a stiffness is negative or above `bounds`.
void validate(const ImpedanceCommand& command, const StiffnessBounds& bounds = {});

/// The command with its quaternion normalised (after validate()).
ImpedanceCommand normalised(const ImpedanceCommand& command);

}  // namespace ilosa::control
