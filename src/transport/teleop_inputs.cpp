#include "transport/teleop_inputs.hpp"

namespace ilosa::transport {

std::vector<session::SessionInput> TeleopInputs::take(const Eigen::Vector3d& u,
                                                      const std::optional<ButtonReading>& buttons) {
  std::vector<session::SessionInput> out;
  if (u != u_sent_) {
    out.push_back(session::SessionInput::teleop(u));
    u_sent_ = u;
  }
  if (!buttons) return out;
  if (buttons->pressed[0] && !buttons_before_[0]) out.push_back(session::SessionInput::goal());
  if (buttons->pressed[1] && !buttons_before_[1])
    out.push_back(session::SessionInput::make_command(session::SessionCommand::kPause));
  buttons_before_ = buttons->pressed;
  return out;
}

}  // namespace ilosa::transport
