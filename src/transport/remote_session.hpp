#pragma once
// The teaching session's core (session::TeachingSession) driven through a transport: the robot's
// state from a RobotLink, the person's device from a TeleopSource, commands from a
// CommandSource. The front end of `ilosa ros-node`; a ROS 2 or direct link would reuse it as is.
//
// Each turn of run(): wait for a state (or the period); apply the commands that arrived; when a
// learner period has passed since the last tick and the state is fresh, one session tick on it,
// and the command it gives goes out through the CommandGuard. Stepping on the state's arrival
// keeps the delay from a measured pose to the command computed from it at the cost of the tick.
// A stale state (older than the guard's timeout) pauses a run: the policy stops and the last safe
// command stays with the robot. On exit the robot is sent a hold at its last pose.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "session/recording.hpp"
#include "session/teaching_session.hpp"
#include "transport/command_guard.hpp"
#include "transport/remote_command.hpp"
#include "transport/robot_link.hpp"
#include "transport/teleop_inputs.hpp"
#include "transport/teleop_source.hpp"

namespace ilosa::transport {

struct RemoteSessionOptions {
  /// The learner's rate (Hz): one session tick per period (the session's policy period).
  double rate_hz = 100.0;
  GuardOptions guard;
  /// A teleoperation offset older than this reads as zero (the device fell silent) (s).
  double teleop_timeout_s = 0.5;
  /// Status reports to the command source, at most this often (Hz); also after every command.
  double status_rate_hz = 10.0;
  /// When not empty: the session is recorded there (session.json, events.csv, model.json), as
  /// `ilosa teach --record` does, so `ilosa teach --replay` reproduces its model.
  std::string record_dir;
  /// Throws ilosa::InvalidInput naming the field.
  void validate() const;
};

struct RemoteSessionStats {
  long ticks = 0;
  long commands = 0;
  long refused_commands = 0;  ///< refused by the session (e.g. train without a demonstration)
  long guarded_commands = 0;  ///< robot commands the guard replaced by the last safe one
  long stale_pauses = 0;      ///< runs paused because the state went stale
  double max_tick_s = 0.0;    ///< the longest session tick (s)
  double total_tick_s = 0.0;  ///< all session ticks together (s): their mean is total / ticks
};

/// Where the front end says what it is doing (stderr in the program, captured in tests).
using RemoteLog = std::function<void(const std::string& line)>;

class RemoteSession {
 public:
  /// `teleop` and `commands` may be null (no device, no remote commands). All must outlive it.
  RemoteSession(session::TeachingSession& session, RobotLink& link, TeleopSource* teleop,
                CommandSource* commands, const RemoteSessionOptions& options, RemoteLog log);

  /// Runs until `stop` turns true.
  RemoteSessionStats run(const std::atomic<bool>& stop);
  /// One turn (run() repeats it): waits up to one period for a state, then acts.
  void turn();
  /// Finishes: a hold at the last pose to the robot, the log closed, the recording written.
  void finish();
  const RemoteSessionStats& stats() const { return stats_; }
  /// The status object the command source receives, as text.
  std::string status_json() const;

 private:
  void apply_commands();
  void apply_teleop();
  void tick(const RobotSample& sample);
  void send(const control::ImpedanceCommand& command);
  void report(bool force);

  session::TeachingSession& session_;
  RobotLink& link_;
  TeleopSource* teleop_;
  CommandSource* commands_;
  RemoteSessionOptions options_;
  RemoteLog log_;
  CommandGuard guard_;
  RemoteSessionStats stats_;
  double period_s_;
  double start_s_;
  double last_tick_s_ = -1e300;  ///< on the robot's clock when it stamps, else arrival
  long last_tick_sequence_ = 0;
  double first_stamp_s_ = -1.0;  ///< the robot's clock at the first tick, when it stamps
  double last_report_s_ = -1e300;
  std::optional<control::RobotState> last_state_;
  TeleopInputs teleop_inputs_;
  std::string last_command_;
  std::string last_error_;
  std::string health_ = "none";
  bool finished_ = false;
};

}  // namespace ilosa::transport
