#include "session/recording.hpp"

#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "control/simbody_panda.hpp"
#include "learners/config_io.hpp"
#include "learners/model_file.hpp"
#include "tasks/task_registry.hpp"

namespace ilosa::session {
namespace {

constexpr const char* kSetupFormat = "ilosa-teach-session";
constexpr int kSetupVersion = 1;

void load_initial_model(TeachingSession& session, const SessionSetup& setup) {
  if (!setup.initial_model.is_null())
    session.load_learner(learners::model_from_json(setup.initial_model));
}

SessionOptions options_for(const SessionSetup& setup, bool write_saves) {
  SessionOptions options;
  options.learner = setup.learner;
  options.policy_period_s = setup.policy_period_s;
  options.write_saves = write_saves;
  return options;
}

}  // namespace

nlohmann::json SessionSetup::to_json() const {
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [name, value] : task_parameters) parameters[name] = value;
  return {{"format", kSetupFormat},
          {"version", kSetupVersion},
          {"task", task},
          {"task_parameters", parameters},
          {"learner", learners::config_to_json(learner)},
          {"robot", external_robot ? "external" : "simulation"},
          {"policy_period_s", policy_period_s}};
}

SessionSetup SessionSetup::from_json(const nlohmann::json& d, const std::string& source) {
  require(d.is_object(), source, ": expected a JSON object");
  require(d.value("format", "") == kSetupFormat, source, ": format must be '", kSetupFormat,
          "', got ", d.contains("format") ? JsonText(d["format"]).str() : "nothing");
  require(d.value("version", 0) == kSetupVersion, source, ": version must be ", kSetupVersion,
          ", got ", d.contains("version") ? JsonText(d["version"]).str() : "nothing");
  SessionSetup s;
  require(d.contains("task") && d["task"].is_string(), source, ": task must be a string");
  s.task = d["task"].get<std::string>();
  if (d.contains("task_parameters")) {
    require(d["task_parameters"].is_object(), source, ": task_parameters must be an object");
    for (auto it = d["task_parameters"].begin(); it != d["task_parameters"].end(); ++it) {
      require(it->is_number(), source, ": task_parameters.", it.key(), " must be a number, got ",
              JsonText(*it));
      s.task_parameters[it.key()] = it->get<double>();
    }
  }
  require(d.contains("learner") && d["learner"].is_object(), source, ": learner must be an object");
  try {
    s.learner = learners::config_from_json(d["learner"]);
  } catch (const InvalidInput& e) {
    throw InvalidInput(source + ": learner: " + e.what());
  }
  const std::string robot = d.value("robot", "simulation");
  require(robot == "simulation" || robot == "external", source,
          ": robot must be 'simulation' or 'external', got '", robot, "'");
  s.external_robot = robot == "external";
  s.policy_period_s = d.value("policy_period_s", 0.01);
  return s;
}

std::unique_ptr<TeachingSession> make_simulated_session(const SessionSetup& setup,
                                                        bool write_saves) {
  auto task = tasks::make_task(setup.task, setup.task_parameters);
  auto robot = std::make_unique<control::SimbodyPanda>(task->robot_options());
  task->build_scene(*robot);
  auto world = make_task_world(std::move(task), *robot);
  auto session = std::make_unique<TeachingSession>(options_for(setup, write_saves),
                                                   std::move(robot), std::move(world));
  load_initial_model(*session, setup);
  return session;
}

std::unique_ptr<TeachingSession> make_external_session(const SessionSetup& setup,
                                                       bool write_saves) {
  auto session = std::make_unique<TeachingSession>(options_for(setup, write_saves));
  load_initial_model(*session, setup);
  return session;
}

void write_recording_setup(const std::string& dir, const SessionSetup& setup) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/session.json", setup.to_json().dump(2) + "\n");
  if (!setup.initial_model.is_null())
    write_file_atomically(dir + "/initial_model.json", setup.initial_model.dump() + "\n");
}

void write_recording_state(const std::string& dir, const TeachingSession& session) {
  session.log().write(dir + "/events.csv");
  if (session.learner() != nullptr) learners::save_model(*session.learner(), dir + "/model.json");
}

Recording read_recording(const std::string& dir) {
  Recording r;
  const std::string setup_path = dir + "/session.json";
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(read_file(setup_path));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(setup_path + ": not valid JSON (" + e.what() + ")");
  }
  r.setup = SessionSetup::from_json(document, setup_path);
  const std::string model_path = dir + "/initial_model.json";
  if (std::filesystem::exists(model_path)) {
    try {
      r.setup.initial_model = nlohmann::json::parse(read_file(model_path));
    } catch (const nlohmann::json::exception& e) {
      throw InvalidInput(model_path + ": not valid JSON (" + e.what() + ")");
    }
  }
  r.log = EventLog::read(dir + "/events.csv");
  return r;
}

void replay_log(TeachingSession& session, const EventLog& log) {
  const bool external = session.robot() == nullptr;
  for (const EventRecord& r : log.records()) {
    if (external) {
      require(r.type != EventRecord::Type::kState || r.tick == session.tick(),
              "events: state of tick ", r.tick, " arrives at tick ", session.tick());
    } else {
      require(r.type != EventRecord::Type::kState,
              "events: a state event in the log of a simulated session (tick ", r.tick, ")");
      while (session.tick() < r.tick) session.advance();
    }
    switch (r.type) {
      case EventRecord::Type::kInput:
        session.input(r.input);
        break;
      case EventRecord::Type::kState:
        session.step(r.state);
        break;
      case EventRecord::Type::kEnd:
        require(session.tick() == r.tick, "events: the end is at tick ", r.tick,
                " but the replay is at tick ", session.tick());
        session.finish_log();
        break;
    }
  }
  require(log.ended(), "events: the log has no end event (the session did not finish)");
}

std::unique_ptr<TeachingSession> replay_recording(const std::string& dir) {
  const Recording r = read_recording(dir);
  auto session = r.setup.external_robot ? make_external_session(r.setup, false)
                                        : make_simulated_session(r.setup, false);
  replay_log(*session, r.log);
  return session;
}

}  // namespace ilosa::session
