#include "control/panda_parameters.hpp"
#include "common/math_constants.hpp"

#include <cmath>

namespace ilosa::control {
namespace {

BodyInertia make_body(double m, double cx, double cy, double cz, double ixx, double iyy, double izz,
                      double ixy, double ixz, double iyz) {
  BodyInertia body;
  body.mass_kg = m;
  body.p_com_m = Eigen::Vector3d(cx, cy, cz);
  body.I_com_kgm2 << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return body;
}

PandaParameters make_panda() {
  PandaParameters p;
  p.joint_xyz_m = {Eigen::Vector3d(0, 0, 0.333),       Eigen::Vector3d(0, 0, 0),
                   Eigen::Vector3d(0, -0.316, 0),      Eigen::Vector3d(0.0825, 0, 0),
                   Eigen::Vector3d(-0.0825, 0.384, 0), Eigen::Vector3d(0, 0, 0),
                   Eigen::Vector3d(0.088, 0, 0)};
  p.joint_roll_rad = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  p.q_min_rad << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973;
  p.q_max_rad << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973;
  p.qd_max_rad_per_s << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;
  p.tau_max_nm << 87, 87, 87, 87, 12, 12, 12;
  p.tau_rate_max_nm_per_s.setConstant(1000.0);
  p.qdd_max_rad_per_s2 << 15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0;
  p.links = {make_body(4.970684, 0.003875, 0.002081, -0.04762, 0.70337, 0.70661, 0.009117,
                       -0.000139, 0.006772, 0.019169),
             make_body(0.646926, -0.003141, -0.02872, 0.003495, 0.007962, 0.02811, 0.025995,
                       -0.003925, 0.010254, 0.000704),
             make_body(3.228604, 0.027518, 0.039252, -0.066502, 0.037242, 0.036155, 0.01083,
                       -0.004761, -0.011396, -0.012805),
             make_body(3.587895, -0.05317, 0.104419, 0.027454, 0.025853, 0.019552, 0.028323,
                       0.007796, -0.001332, 0.008641),
             make_body(1.225946, -0.011953, 0.041065, -0.038437, 0.035549, 0.029474, 0.008627,
                       -0.002117, -0.004037, 0.000229),
             make_body(1.666555, 0.060149, -0.014117, -0.010517, 0.001964, 0.004354, 0.005433,
                       0.000109, -0.001158, 0.000341),
             make_body(0.735522, 0.010517, -0.004252, 0.061597, 0.012516, 0.010027, 0.004815,
                       -0.000428, -0.001196, -0.000741)};
  p.hand = make_body(0.73, -0.01, 0, 0.03, 0.001, 0.0025, 0.0017, 0, 0, 0);
  p.friction_phi1_nm << 0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489;
  p.friction_phi2_s_per_rad << 5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336;
  p.friction_phi3_rad_per_s << 0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047,
      0.0035526;
  p.q_start_rad << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  return p;
}

}  // namespace

const PandaParameters& panda_parameters() {
  static const PandaParameters params = make_panda();
  return params;
}

Vector7d panda_friction_torque(const PandaParameters& params, const Vector7d& qd_rad_per_s) {
  Vector7d tau;
  for (int i = 0; i < kNumJoints; ++i) {
    const double phi1 = params.friction_phi1_nm[i];
    const double phi2 = params.friction_phi2_s_per_rad[i];
    const double phi3 = params.friction_phi3_rad_per_s[i];
    tau[i] = phi1 / (1.0 + std::exp(-phi2 * (qd_rad_per_s[i] + phi3))) -
             phi1 / (1.0 + std::exp(-phi2 * phi3));
  }
  return tau;
}

}  // namespace ilosa::control
