#include "control/impedance_command.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "common/errors.hpp"

namespace ilosa::control {
namespace {

template <typename Derived>
std::string to_text(const Eigen::MatrixBase<Derived>& v) {
  std::ostringstream out;
  out.precision(6);
  out << "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  out << ")";
  return out.str();
}

}  // namespace

void validate(const ImpedanceCommand& command, const StiffnessBounds& bounds) {
  require(command.p_WD.allFinite(),
          "impedance command: attractor position p_WD must be finite, got ", to_text(command.p_WD));
  const Eigen::Vector4d q = command.Q_WD.coeffs();
  require(q.allFinite() && std::abs(q.norm() - 1.0) < 1e-3,
          "impedance command: attractor orientation Q_WD must be a finite unit quaternion, got "
          "(x, y, z, w) = ",
          to_text(q));
  require(command.stiffness.allFinite() && (command.stiffness.array() >= 0.0).all(),
          "impedance command: stiffness must be finite and >= 0, got ", to_text(command.stiffness));
  require((command.stiffness.head<3>().array() <= bounds.max_translational_n_per_m).all(),
          "impedance command: translational stiffness must be <= ",
          bounds.max_translational_n_per_m, " N/m, got ", to_text(command.stiffness.head<3>()));
  require((command.stiffness.tail<3>().array() <= bounds.max_rotational_nm_per_rad).all(),
          "impedance command: rotational stiffness must be <= ", bounds.max_rotational_nm_per_rad,
          " Nm/rad, got ", to_text(command.stiffness.tail<3>()));
  require(command.q_ns_rad.allFinite(),
          "impedance command: null-space reference q_ns_rad must be finite, got ",
          to_text(command.q_ns_rad));
  require(std::isfinite(command.k_ns_nm_per_rad) && command.k_ns_nm_per_rad >= 0.0 &&
              command.k_ns_nm_per_rad <= bounds.max_null_space_nm_per_rad,
          "impedance command: null-space stiffness k_ns_nm_per_rad must be in [0, ",
          bounds.max_null_space_nm_per_rad, "], got ", command.k_ns_nm_per_rad);
}

ImpedanceCommand normalised(const ImpedanceCommand& command) {
  ImpedanceCommand out = command;
  out.Q_WD.normalize();
  return out;
}

}  // namespace ilosa::control
