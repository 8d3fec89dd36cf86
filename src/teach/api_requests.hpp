#pragma once
// The HTTP/JSON API of `ilosa teach` (docs/teach.md) as plain functions, free of the server:
// request bodies to session inputs, and the session's view to the JSON the page and scripted
// clients read. Every malformed body is an ilosa::InvalidInput naming what is wrong; the server
// answers it with HTTP 400 {"error": "..."}.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "session/session_input.hpp"
#include "session/teaching_session.hpp"

namespace ilosa::teach {

/// Request bodies above this are refused (the largest valid one is well under 1 KiB).
inline constexpr std::size_t kMaxRequestBytes = 4096;

/// POST /api/command: {"command": "demonstrate"|"stop"|"train"|"run"|"pause"|"reset"|"goal"|
/// "undo-last-round"} or {"command": "save", "path": "M.json"}.
session::SessionInput parse_command_request(const std::string& body);

/// POST /api/input: {"hand_force": [fx, fy, fz]} (N on the TCP, held until the next input),
/// {"teleop": [ux, uy, uz]}, {"gripper": width_m}; one key or several.
std::vector<session::SessionInput> parse_input_request(const std::string& body);

/// How the real-time loop keeps up (reported with the state).
struct LoopStats {
  double real_time_factor = 0;  ///< simulated over wall-clock time, over the last second
  long missed_deadlines = 0;    ///< ticks that started more than one period late
  double speed = 1;             ///< the requested speed (--speed)
  bool running = false;
};

/// GET /api/state: phase, t, tcp, attractor, stiffness, variance, n_data, real_time_factor
/// (the contract), and more for the panel (docs/teach.md lists every key).
nlohmann::json state_json(const session::SessionView& view, const LoopStats& loop);

}  // namespace ilosa::teach
