#pragma once
// A teleoperation device's readings as the session's inputs, for every front end that has one
// (`ilosa ros-node` with spacenav_node, `ilosa teach` with a SpaceNavigator on this machine):
// the offset u when it changed, a press of button 0 as the goal label and of button 1 as
// pause / resume (a press counts once, on its down edge).
#include <array>
#include <optional>
#include <vector>

#include "session/session_input.hpp"
#include "transport/teleop_source.hpp"

namespace ilosa::transport {

class TeleopInputs {
 public:
  /// The inputs for offset `u` (already zero when the device fell silent) and `buttons`.
  std::vector<session::SessionInput> take(const Eigen::Vector3d& u,
                                          const std::optional<ButtonReading>& buttons);

 private:
  Eigen::Vector3d u_sent_ = Eigen::Vector3d::Zero();
  std::array<bool, 2> buttons_before_ = {false, false};
};

}  // namespace ilosa::transport
