#pragma once
// Small deterministic demonstrations and learners shared by the learner tests.
#include <cmath>
#include <string>

#include "learners/demonstration.hpp"
#include "learners/ilosa_learner.hpp"

namespace ilosa::learners::testing {

/// The trained optimum of data/reference-replay (its README), used with optimizer "none" until
/// hyper-parameter training lands.
inline constexpr const char* kTrainedKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=[0.2,0.2,0.2],"
    "bounds=[0.025,0.2])+white(noise=0.0001,bounds=[0.0001,0.0005])";

/// A shorter length scale, so that the variance changes within a few centimetres.
inline constexpr const char* kShortKernel =
    "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=[0.05,0.05,0.05],"
    "bounds=[0.025,0.2])+white(noise=0.0001,bounds=[0.0001,0.0005])";

/// `samples` points at 10 Hz along a quarter circle of radius 0.2 m in z = 0.3 m, turning
/// the orientation slowly about z, gripper closing; with `joints` columns if joints > 0.
inline Demonstration arc_demonstration(int samples = 40, int joints = 0, double phase = 0) {
  Demonstration d;
  d.time_s.resize(samples);
  d.positions_m.resize(samples, 3);
  d.orientations.resize(samples, 4);
  d.gripper_width_m.resize(samples);
  d.joints_rad.resize(samples, joints);
  for (int i = 0; i < samples; ++i) {
    const double s = phase + 0.5 * M_PI * i / (samples - 1);
    d.time_s(i) = 0.1 * i;
    d.positions_m.row(i) << 0.4 + 0.2 * std::cos(s), 0.2 * std::sin(s), 0.3;
    const double yaw = 0.2 * s;
    d.orientations.row(i) << std::cos(yaw / 2), 0, 0, std::sin(yaw / 2);
    d.gripper_width_m(i) = 0.08 - 0.001 * i;
    for (int j = 0; j < joints; ++j) d.joints_rad(i, j) = 0.1 * j + 0.3 * std::sin(s + j);
  }
  return d;
}

inline LearnerConfig fixed_kernel_config(const std::string& kernel = kTrainedKernel) {
  LearnerConfig config;
  config.attractor_kernel = kernel;
  config.optimizer = "none";
  return config;
}

}  // namespace ilosa::learners::testing
