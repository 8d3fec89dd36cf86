#pragma once
// The event log of a teaching session: every accepted input with the tick it was applied
// before, the measured states of an external robot, and the tick the session ended at. CSV,
// one event per line (docs/session.md):
//
//   tick,time_s,event,command,values,path
//   0,0,command,demonstrate,,
//   12,0.12,hand_force,,0 0 15,
//   530,5.3,command,save,,"out/model, final.json"
//   530,5.3,end,,,
//
// `event` is hand_force, teleop, goal, gripper, command, state or end; `values` holds the
// numbers, space-separated with 17 significant digits (so they read back bit for bit): three
// for hand_force and teleop, one for gripper, and for state `t q1..q7 x y z qw qx qy qz gripper`.
// `path` (save only) is quoted as CSV quotes fields.
#include <string>
#include <vector>

#include "control/robot.hpp"
#include "session/session_input.hpp"

namespace ilosa::session {

struct EventRecord {
  enum class Type { kInput, kState, kEnd };
  Type type = Type::kInput;
  long tick = 0;
  double time_s = 0.0;
  SessionInput input;         ///< kInput
  control::RobotState state;  ///< kState: only the fields the session reads
};

class EventLog {
 public:
  void add_input(long tick, double time_s, const SessionInput& input);
  /// Keeps the state's time, joints, TCP pose and gripper width (what the session reads).
  void add_state(long tick, const control::RobotState& state);
  void add_end(long tick, double time_s);
  void clear() { records_.clear(); }
  const std::vector<EventRecord>& records() const { return records_; }
  bool ended() const {
    return !records_.empty() && records_.back().type == EventRecord::Type::kEnd;
  }

  std::string to_csv() const;
  /// Atomic write of to_csv().
  void write(const std::string& path) const;
  /// Throws ilosa::InvalidInput naming `source`, the line and the column that is wrong.
  static EventLog parse(const std::string& csv, const std::string& source);
  static EventLog read(const std::string& path);

 private:
  std::vector<EventRecord> records_;
};

}  // namespace ilosa::session
