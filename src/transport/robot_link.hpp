#pragma once
// A robot whose state arrives from outside the process (over ROS today): the newest measured
// state with the time it arrived, and a way to send impedance commands. The learner's front end
// reads it at its own rate; the link never blocks and never invents a state.
#include <optional>

#include "control/impedance_command.hpp"
#include "control/robot.hpp"

namespace ilosa::transport {

/// One measured state and when the link received it (seconds on the link's clock, now_s()).
struct RobotSample {
  control::RobotState state;  ///< time_s is the link's receive time, not the robot's clock
  bool has_joints = false;    ///< q_rad was received (joint states arrive on their own topic)
  double received_s = 0.0;
  /// The robot's clock at the measurement (the message's stamp, s), 0 when it sent none. The
  /// front end measures its period and the session's time on it, so that the learner steps on
  /// the robot's time as in-process, whatever the delays of the messages.
  double stamp_s = 0.0;
  /// Counts the measurements the link received (1 for the first): a front end steps once per
  /// measurement, never twice on the same one, so every command answers a new state.
  long sequence = 0;
};

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  /// The newest valid state; nullopt before the first one arrived. Invalid messages never
  /// replace a valid one (the link logs them).
  virtual std::optional<RobotSample> latest_state() = 0;
  /// Blocks until a state newer than the last one returned by latest_state() arrives or
  /// `timeout_s` passes; true if one arrived. A front end steps on arrival, so that a command
  /// follows the state it was computed from with the least delay.
  virtual bool wait_for_state(double timeout_s) = 0;
  /// Sends a command the caller has validated (control::validate); it must be finite.
  virtual void send_command(const control::ImpedanceCommand& command) = 0;
  /// The link's clock (s, monotonic), the clock of RobotSample::received_s.
  virtual double now_s() const = 0;

 protected:
  RobotLink() = default;
};

}  // namespace ilosa::transport
