#include "session/session_input.hpp"

#include <cmath>
#include <utility>

#include "common/errors.hpp"

namespace ilosa::session {
namespace {

struct CommandName {
  SessionCommand command;
  const char* name;
};
constexpr CommandName kCommands[] = {
    {SessionCommand::kDemonstrate, "demonstrate"},
    {SessionCommand::kStop, "stop"},
    {SessionCommand::kTrain, "train"},
    {SessionCommand::kRun, "run"},
    {SessionCommand::kPause, "pause"},
    {SessionCommand::kReset, "reset"},
    {SessionCommand::kSave, "save"},
    {SessionCommand::kUndoLastRound, "undo-last-round"},
};

struct KindName {
  InputKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {InputKind::kHandForce, "hand_force"},
    {InputKind::kTeleop, "teleop"},
    {InputKind::kGoal, "goal"},
    {InputKind::kGripper, "gripper"},
    {InputKind::kCommand, "command"},
};

std::string vector_text(const Eigen::Vector3d& v) {
  return detail::concat("[", v.x(), ", ", v.y(), ", ", v.z(), "]");
}

}  // namespace

const char* command_name(SessionCommand command) {
  for (const auto& c : kCommands)
    if (c.command == command) return c.name;
  ILOSA_DEMAND(false);
  return "";
}

SessionCommand parse_command(const std::string& name, const std::string& field) {
  for (const auto& c : kCommands)
    if (name == c.name) return c.command;
  throw InvalidInput(field + ": unknown command '" + name +
                     "' (known: demonstrate, stop, train, run, pause, reset, goal, save, "
                     "undo-last-round)");
}

const char* input_kind_name(InputKind kind) {
  for (const auto& k : kKinds)
    if (k.kind == kind) return k.name;
  ILOSA_DEMAND(false);
  return "";
}

InputKind parse_input_kind(const std::string& name, const std::string& field) {
  for (const auto& k : kKinds)
    if (name == k.name) return k.kind;
  throw InvalidInput(field + ": unknown event '" + name +
                     "' (known: hand_force, teleop, goal, gripper, command)");
}

SessionInput SessionInput::hand_force(const Eigen::Vector3d& force_n) {
  SessionInput in;
  in.kind = InputKind::kHandForce;
  in.value = force_n;
  return in;
}

SessionInput SessionInput::teleop(const Eigen::Vector3d& u) {
  SessionInput in;
  in.kind = InputKind::kTeleop;
  in.value = u;
  return in;
}

SessionInput SessionInput::goal() {
  SessionInput in;
  in.kind = InputKind::kGoal;
  return in;
}

SessionInput SessionInput::gripper(double width_m) {
  SessionInput in;
  in.kind = InputKind::kGripper;
  in.value = Eigen::Vector3d(width_m, 0, 0);
  return in;
}

SessionInput SessionInput::make_command(SessionCommand command, std::string path) {
  SessionInput in;
  in.kind = InputKind::kCommand;
  in.command = command;
  in.path = std::move(path);
  return in;
}

void require_printable_path(const std::string& path, const std::string& field) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto byte = static_cast<unsigned char>(path[i]);
    require(byte >= 0x20 && byte != 0x7f, field, ": the path may not hold a control character (a ",
            "line break, a tab, a NUL), got byte ", static_cast<int>(byte), " at position ", i);
  }
}

void SessionInput::validate() const {
  switch (kind) {
    case InputKind::kHandForce:
      require(value.allFinite() && value.norm() <= kMaxHandForceN,
              "hand_force: ", vector_text(value), " must be finite with a magnitude of at most ",
              kMaxHandForceN, " N");
      break;
    case InputKind::kTeleop:
      require(value.allFinite() && value.cwiseAbs().maxCoeff() <= 1.0,
              "teleop: ", vector_text(value), " must have every component in [-1, 1]");
      break;
    case InputKind::kGripper:
      require(std::isfinite(value.x()) && value.x() >= 0 && value.x() <= kMaxGripperWidthM,
              "gripper: ", value.x(), " m must be within [0, ", kMaxGripperWidthM, "]");
      break;
    case InputKind::kCommand:
      require(command != SessionCommand::kSave || !path.empty(),
              "save: a \"path\" for the model file is required");
      require_printable_path(path, "save");
      break;
    case InputKind::kGoal:
      break;
  }
}

}  // namespace ilosa::session
