// The live session's HTTP/JSON API (`ilosa teach`): any body of POST /api/command or POST
// /api/input gives session inputs that are within their limits, or InvalidInput (HTTP 400). An
// accepted input goes into the session's event log, so it must also read back from the log as
// the same input: a recording replays bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "session/event_log.hpp"
#include "session/session_input.hpp"
#include "teach/api_requests.hpp"

namespace {

using ilosa::session::InputKind;
using ilosa::session::SessionInput;

void check_limits(const SessionInput& in) {
  switch (in.kind) {
    case InputKind::kHandForce:
      if (!in.value.allFinite() || in.value.norm() > ilosa::session::kMaxHandForceN)
        __builtin_trap();
      break;
    case InputKind::kTeleop:
      if (!in.value.allFinite() || in.value.cwiseAbs().maxCoeff() > 1.0) __builtin_trap();
      break;
    case InputKind::kGripper:
      if (!(in.value.x() >= 0 && in.value.x() <= ilosa::session::kMaxGripperWidthM))
        __builtin_trap();
      break;
    case InputKind::kCommand:
      if (in.command == ilosa::session::SessionCommand::kSave && in.path.empty()) __builtin_trap();
      break;
    case InputKind::kGoal:
      break;
  }
}

bool same(const SessionInput& a, const SessionInput& b) {
  return a.kind == b.kind && a.value == b.value && a.command == b.command && a.path == b.path;
}

void check_logged(const std::vector<SessionInput>& inputs) {
  ilosa::session::EventLog log;
  for (const auto& in : inputs) log.add_input(7, 0.07, in);
  const auto again = ilosa::session::EventLog::parse(log.to_csv(), "fuzz events");
  if (again.records().size() != inputs.size()) __builtin_trap();
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (!same(again.records()[i].input, inputs[i])) __builtin_trap();
}

}  // namespace

// What happens after a body is accepted is outside the try blocks: an exception there (the event
// log refusing an input the API accepted) escapes and fails the run.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string body(reinterpret_cast<const char*>(data), size);
  std::vector<SessionInput> commands, inputs;
  try {
    commands.push_back(ilosa::teach::parse_command_request(body));
  } catch (const ilosa::InvalidInput&) {
  }
  try {
    inputs = ilosa::teach::parse_input_request(body);
    if (inputs.empty()) __builtin_trap();
  } catch (const ilosa::InvalidInput&) {
  }
  for (const auto& in : commands)
    if (in.kind != InputKind::kCommand && in.kind != InputKind::kGoal) __builtin_trap();
  for (const auto* accepted : {&commands, &inputs}) {
    for (const auto& in : *accepted) check_limits(in);
    check_logged(*accepted);
  }
  return 0;
}
