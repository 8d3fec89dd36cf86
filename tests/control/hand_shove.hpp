#pragma once
// The shove the reflex and motion-peak tests give the arm: 200 N sideways on the hand for 0.3 s,
// as a falling weight would give, which drives the TCP past 1.7 m/s within a few tenths of a
// second (beyond what the Panda allows).
#include <memory>
#include <vector>

#include "control/external_forces.hpp"
#include "control/simbody_panda.hpp"

namespace ilosa::control {

inline void add_hand_shove(SimbodyPanda& robot) {
  Vector6d F = Vector6d::Zero();
  F[1] = 200.0;
  robot.add_tcp_wrench_source(
      std::make_shared<ScheduledWrench>(std::vector<ScheduledWrench::Segment>{{0.0, 0.3, F}}));
}

}  // namespace ilosa::control
