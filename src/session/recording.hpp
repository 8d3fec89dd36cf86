#pragma once
// A recorded teaching session on disk, and its deterministic replay (docs/session.md):
//
//   DIR/session.json        what the session was set up with (task, parameters, learner config,
//                           in-process simulation or external robot)
//   DIR/initial_model.json  the model it started from (only with --model)
//   DIR/events.csv          the event log (session/event_log.hpp)
//   DIR/model.json          the model at the end of the session
//
// Replaying the events through a fresh session built from session.json (and initial_model.json)
// gives the same model bit for bit: the simulation, the learner and its training are
// deterministic, and every input is applied before the same tick as live.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "learners/learner_config.hpp"
#include "session/teaching_session.hpp"
#include "tasks/task_parameters.hpp"

namespace ilosa::session {

struct SessionSetup {
  std::string task = "unplug";
  tasks::ParameterMap task_parameters;
  learners::LearnerConfig learner;
  nlohmann::json initial_model;   ///< a model document, or null to start untrained
  bool external_robot = false;    ///< the robot's states came from outside (ROS)
  double policy_period_s = 0.01;  ///< of the external robot

  nlohmann::json to_json() const;  ///< without the initial model
  /// Throws ilosa::InvalidInput naming `source` and the field.
  static SessionSetup from_json(const nlohmann::json& document, const std::string& source);
};

/// The task's scene on a fresh simulated Panda, reset to the start; the initial model loaded.
std::unique_ptr<TeachingSession> make_simulated_session(const SessionSetup& setup,
                                                        bool write_saves = true);
/// A session for an external robot (no simulation); the initial model loaded.
std::unique_ptr<TeachingSession> make_external_session(const SessionSetup& setup,
                                                       bool write_saves = true);

/// Writes session.json and initial_model.json (at the start of a recording).
void write_recording_setup(const std::string& dir, const SessionSetup& setup);
/// Writes events.csv and, if the session has a learner, model.json (each atomically).
void write_recording_state(const std::string& dir, const TeachingSession& session);

struct Recording {
  SessionSetup setup;
  EventLog log;
};
/// Throws ilosa::InvalidInput naming the file and what is wrong.
Recording read_recording(const std::string& dir);

/// Feeds `log` through `session` (fresh, built from the same setup) up to its end: inputs before
/// the tick they were applied before, and the logged states of an external robot.
void replay_log(TeachingSession& session, const EventLog& log);

/// read_recording + make_*_session (saves not written again) + replay_log.
std::unique_ptr<TeachingSession> replay_recording(const std::string& dir);

}  // namespace ilosa::session
