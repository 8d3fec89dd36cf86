#include "transport/command_guard.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::transport {

void GuardOptions::validate() const {
  require(std::isfinite(stale_timeout_s) && stale_timeout_s > 0.0 && stale_timeout_s <= 10.0,
          "stale_timeout_s must be in (0, 10] s, got ", stale_timeout_s);
}

const char* to_string(StateHealth health) {
  switch (health) {
    case StateHealth::kNone:
      return "none";
    case StateHealth::kFresh:
      return "fresh";
    case StateHealth::kStale:
      return "stale";
  }
  return "?";
}

CommandGuard::CommandGuard(const GuardOptions& options) : options_(options) { options_.validate(); }

StateHealth CommandGuard::check_state(const std::optional<RobotSample>& sample,
                                      double now_s) const {
  if (!sample) return StateHealth::kNone;
  return now_s - sample->received_s > options_.stale_timeout_s ? StateHealth::kStale
                                                               : StateHealth::kFresh;
}

std::optional<control::ImpedanceCommand> CommandGuard::filter(
    const control::ImpedanceCommand& proposed, std::string& rejected) {
  rejected.clear();
  try {
    control::validate(proposed, options_.bounds);
    last_safe_ = control::normalised(proposed);
  } catch (const InvalidInput& e) {
    rejected = e.what();
  }
  return last_safe_;
}

control::ImpedanceCommand passive_command(const control::RobotState& at) {
  control::ImpedanceCommand command = hold_command(at);
  command.stiffness.setZero();
  command.k_ns_nm_per_rad = 0.0;
  return command;
}

control::ImpedanceCommand hold_command(const control::RobotState& at) {
  control::ImpedanceCommand command;
  command.p_WD = at.p_WE_m;
  command.Q_WD = at.Q_WE.normalized();
  command.q_ns_rad = at.q_rad;
  return command;
}

}  // namespace ilosa::transport
