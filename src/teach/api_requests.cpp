#include "teach/api_requests.hpp"

#include <cmath>

#include "common/errors.hpp"
#include "common/json_text.hpp"

namespace ilosa::teach {
namespace {

nlohmann::json parse_object(const std::string& body) {
  require(body.size() <= kMaxRequestBytes, "body: ", body.size(), " bytes, at most ",
          kMaxRequestBytes, " are accepted");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(body);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("body: not valid JSON (") + e.what() + ")");
  }
  require(document.is_object(), "body: expected a JSON object, got ", JsonText(document));
  return document;
}

Eigen::Vector3d vector3(const nlohmann::json& value, const std::string& key) {
  require(value.is_array() && value.size() == 3, key, ": expected an array of 3 numbers, got ",
          JsonText(value));
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    require(value[static_cast<std::size_t>(i)].is_number(), key, "[", i,
            "]: expected a number, got ", JsonText(value[static_cast<std::size_t>(i)]));
    out(i) = value[static_cast<std::size_t>(i)].get<double>();
  }
  return out;
}

nlohmann::json array3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

session::SessionInput parse_command_request(const std::string& body) {
  const nlohmann::json d = parse_object(body);
  for (auto it = d.begin(); it != d.end(); ++it)
    require(it.key() == "command" || it.key() == "path", "body: unknown key '", it.key(),
            "' (known: command, path)");
  require(d.contains("command") && d["command"].is_string(), "command: expected a string, got ",
          d.contains("command") ? JsonText(d["command"]).str() : "nothing");
  const std::string name = d["command"].get<std::string>();
  session::SessionInput in;
  if (name == "goal") {
    in = session::SessionInput::goal();
  } else {
    const session::SessionCommand command = session::parse_command(name, "command");
    std::string path;
    if (d.contains("path")) {
      require(d["path"].is_string(), "path: expected a string, got ", JsonText(d["path"]));
      path = d["path"].get<std::string>();
    }
    require(command == session::SessionCommand::kSave || !d.contains("path"),
            "path: only the save command takes a path");
    in = session::SessionInput::make_command(command, path);
  }
  in.validate();
  return in;
}

std::vector<session::SessionInput> parse_input_request(const std::string& body) {
  const nlohmann::json d = parse_object(body);
  require(!d.empty(), "body: expected hand_force, teleop or gripper");
  std::vector<session::SessionInput> out;
  for (auto it = d.begin(); it != d.end(); ++it) {
    const std::string& key = it.key();
    if (key == "hand_force") {
      out.push_back(session::SessionInput::hand_force(vector3(*it, key)));
    } else if (key == "teleop") {
      out.push_back(session::SessionInput::teleop(vector3(*it, key)));
    } else if (key == "gripper") {
      require(it->is_number(), "gripper: expected a number (m), got ", JsonText(*it));
      out.push_back(session::SessionInput::gripper(it->get<double>()));
    } else {
      throw InvalidInput("body: unknown key '" + key + "' (known: hand_force, teleop, gripper)");
    }
    out.back().validate();
  }
  return out;
}

nlohmann::json state_json(const session::SessionView& v, const LoopStats& loop) {
  const auto& s = v.robot;
  const auto& c = v.output.command;
  nlohmann::json out;
  out["phase"] = session::phase_name(v.phase);
  out["t"] = v.time_s;
  out["tick"] = v.tick;
  out["tcp"] = array3(s.p_WE_m);
  out["tcp_orientation"] = {s.Q_WE.w(), s.Q_WE.x(), s.Q_WE.y(), s.Q_WE.z()};
  out["tcp_velocity"] = array3(s.V_WE.head<3>());
  out["q"] = std::vector<double>(s.q_rad.data(), s.q_rad.data() + s.q_rad.size());
  out["gripper"] = s.gripper_width_m;
  out["mode"] = v.output.mode == control::ControlMode::kKinesthetic ? "kinesthetic" : "impedance";
  // What the controller is told: in kinesthetic mode nothing holds the arm.
  const bool compliant = v.output.mode == control::ControlMode::kKinesthetic;
  out["attractor"] = array3(compliant ? s.p_WE_m : c.p_WD);
  out["stiffness"] = compliant ? nlohmann::json{0.0, 0.0, 0.0} : array3(c.stiffness.head<3>());
  out["has_learner"] = v.has_learner;
  out["variance"] = v.has_learner ? v.learner.variance : 0.0;
  out["prior_variance"] = v.has_learner ? v.learner.prior_variance : 0.0;
  out["attractor_distance"] =
      array3(v.has_learner ? v.learner.attractor_distance_m : Eigen::Vector3d::Zero().eval());
  out["stabilizing_force"] =
      array3(v.has_learner ? v.learner.stabilizing_force_n : Eigen::Vector3d::Zero().eval());
  out["n_data"] = v.n_data;
  out["demonstrations"] = v.demonstrations;
  out["demonstration_samples"] = v.demonstration_samples;
  out["rounds"] = v.rounds;
  out["hand_force"] = array3(v.hand_force_n);
  out["teleop"] = array3(v.teleop);
  out["feedback"] = v.last_tick_feedback;
  out["model_version"] = v.model_version;
  out["last_input"] = v.last_input;
  out["notice"] = v.notice;
  out["real_time_factor"] = loop.real_time_factor;
  out["missed_deadlines"] = loop.missed_deadlines;
  out["speed"] = loop.speed;
  return out;
}

}  // namespace ilosa::teach
