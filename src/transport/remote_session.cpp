#include "transport/remote_session.hpp"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"

namespace ilosa::transport {
namespace {

session::SessionInput to_session_input(const RemoteCommand& command) {
  using session::SessionCommand;
  using session::SessionInput;
  switch (command.kind) {
    case RemoteCommandKind::kDemonstrate:
      return SessionInput::make_command(SessionCommand::kDemonstrate);
    case RemoteCommandKind::kStop:
      return SessionInput::make_command(SessionCommand::kStop);
    case RemoteCommandKind::kTrain:
      return SessionInput::make_command(SessionCommand::kTrain);
    case RemoteCommandKind::kRun:
      return SessionInput::make_command(SessionCommand::kRun);
    case RemoteCommandKind::kPause:
      return SessionInput::make_command(SessionCommand::kPause);
    case RemoteCommandKind::kGoal:
      return SessionInput::goal();
    case RemoteCommandKind::kSave:
      return SessionInput::make_command(SessionCommand::kSave, command.path);
    case RemoteCommandKind::kReset:
      return SessionInput::make_command(SessionCommand::kReset);
  }
  ILOSA_DEMAND(false);
  return {};
}

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

void RemoteSessionOptions::validate() const {
  require(std::isfinite(rate_hz) && rate_hz >= 1.0 && rate_hz <= 1000.0,
          "--rate must be in [1, 1000] Hz, got ", rate_hz);
  guard.validate();
  require(std::isfinite(teleop_timeout_s) && teleop_timeout_s > 0.0,
          "teleop_timeout_s must be > 0, got ", teleop_timeout_s);
  require(std::isfinite(status_rate_hz) && status_rate_hz > 0.0, "status_rate_hz must be > 0, got ",
          status_rate_hz);
}

RemoteSession::RemoteSession(session::TeachingSession& session, RobotLink& link,
                             TeleopSource* teleop, CommandSource* commands,
                             const RemoteSessionOptions& options, RemoteLog log)
    : session_(session),
      link_(link),
      teleop_(teleop),
      commands_(commands),
      options_(options),
      log_(std::move(log)),
      guard_(options.guard),
      period_s_(1.0 / options.rate_hz),
      start_s_(link.now_s()) {
  options_.validate();
  if (!log_) log_ = [](const std::string&) {};
}

RemoteSessionStats RemoteSession::run(const std::atomic<bool>& stop) {
  while (!stop) turn();
  finish();
  return stats_;
}

void RemoteSession::turn() {
  link_.wait_for_state(period_s_);
  apply_commands();
  const std::optional<RobotSample> sample = link_.latest_state();
  const double now = link_.now_s();
  const StateHealth health = guard_.check_state(sample, now);
  const std::string health_name = to_string(health);
  if (health_name != health_) {
    log_("robot state " + health_name +
         (health == StateHealth::kStale ? " (older than the stale timeout)" : ""));
    health_ = health_name;
  }
  if (health == StateHealth::kStale && session_.phase() == session::Phase::kRun) {
    // The policy must not act on a pose it has not seen: pause; the robot keeps the last
    // command it was sent.
    session_.input(session::SessionInput::make_command(session::SessionCommand::kPause));
    ++stats_.stale_pauses;
    log_("run paused: no fresh robot state");
  }
  // A tick only on a measurement not yet answered: ticking on a timer instead would answer an
  // old pose and then make the next one wait for the following period.
  if (health == StateHealth::kFresh && sample->has_joints &&
      sample->sequence != last_tick_sequence_) {
    // The period on the robot's clock when it stamps its states (a robot restarted with an
    // earlier clock starts the count anew), else on the arrival times.
    const double t = sample->stamp_s > 0.0 ? sample->stamp_s : sample->received_s;
    if (t < last_tick_s_) last_tick_s_ = -1e300;
    if (t - last_tick_s_ >= period_s_ - 1e-4) {
      apply_teleop();
      tick(*sample);
      last_tick_s_ = t;
      last_tick_sequence_ = sample->sequence;
    }
  }
  report(false);
}

void RemoteSession::apply_commands() {
  if (commands_ == nullptr) return;
  for (const RemoteCommand& command : commands_->take_pending()) {
    ++stats_.commands;
    last_command_ = to_string(command);
    try {
      session_.input(to_session_input(command));
      last_error_.clear();
      log_("command " + last_command_ + " -> " + session::phase_name(session_.phase()));
      if (command.kind == RemoteCommandKind::kSave && !options_.record_dir.empty()) {
        session::write_recording_state(options_.record_dir, session_);
      }
    } catch (const InvalidInput& e) {
      ++stats_.refused_commands;
      last_error_ = e.what();
      log_("command " + last_command_ + " refused: " + last_error_);
    }
    report(true);
  }
}

void RemoteSession::apply_teleop() {
  if (teleop_ == nullptr) return;
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  const std::optional<TeleopReading> offset = teleop_->latest_offset();
  if (offset && link_.now_s() - offset->received_s <= options_.teleop_timeout_s) u = offset->u;
  for (const session::SessionInput& in : teleop_inputs_.take(u, teleop_->latest_buttons())) {
    try {
      session_.input(in);
      if (in.kind != session::InputKind::kTeleop)
        log_(in.kind == session::InputKind::kGoal ? "button 0: goal" : "button 1: pause");
    } catch (const InvalidInput& e) {
      log_(std::string("button refused: ") + e.what());
    }
  }
}

void RemoteSession::tick(const RobotSample& sample) {
  control::RobotState state = sample.state;
  if (sample.stamp_s > 0.0) {
    if (first_stamp_s_ < 0.0) first_stamp_s_ = sample.stamp_s;
    state.time_s = sample.stamp_s - first_stamp_s_;
  } else {
    state.time_s = sample.received_s - start_s_;
  }
  const double t0 = steady_s();
  const session::TickOutput out = session_.step(state);
  const double tick_s = steady_s() - t0;
  stats_.max_tick_s = std::max(stats_.max_tick_s, tick_s);
  stats_.total_tick_s += tick_s;
  ++stats_.ticks;
  last_state_ = state;
  control::ImpedanceCommand command = out.command;
  if (out.mode == control::ControlMode::kKinesthetic) {
    // How the authors make their controller passive for a demonstration: zero stiffness.
    command = passive_command(state);
  }
  send(command);
}

void RemoteSession::send(const control::ImpedanceCommand& command) {
  std::string rejected;
  const std::optional<control::ImpedanceCommand> safe = guard_.filter(command, rejected);
  if (!rejected.empty()) {
    ++stats_.guarded_commands;
    log_("command not sent (" + rejected + "); " +
         (safe ? "repeating the last safe one" : "nothing safe to send yet"));
  }
  if (safe) link_.send_command(*safe);
}

void RemoteSession::finish() {
  if (finished_) return;
  finished_ = true;
  if (last_state_) send(hold_command(*last_state_));
  session_.finish_log();
  if (!options_.record_dir.empty()) session::write_recording_state(options_.record_dir, session_);
  report(true);
}

std::string RemoteSession::status_json() const {
  const session::SessionView& view = session_.view();
  nlohmann::json j;
  j["phase"] = session::phase_name(view.phase);
  j["tick"] = view.tick;
  j["time_s"] = view.time_s;
  j["state"] = health_;
  j["commands_received"] = stats_.commands;
  j["last_command"] = last_command_;
  j["error"] = last_error_;
  j["demonstrations"] = view.demonstrations;
  j["n_data"] = static_cast<long>(view.n_data);
  j["rounds"] = view.rounds;
  j["notice"] = view.notice;
  j["finished"] = finished_;
  return j.dump();
}

void RemoteSession::report(bool force) {
  if (commands_ == nullptr) return;
  const double now = link_.now_s();
  if (!force && now - last_report_s_ < 1.0 / options_.status_rate_hz) return;
  last_report_s_ = now;
  commands_->report(status_json());
}

}  // namespace ilosa::transport
