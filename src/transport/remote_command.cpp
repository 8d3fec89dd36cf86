#include "transport/remote_command.hpp"

#include <sstream>

#include "common/errors.hpp"

namespace ilosa::transport {
namespace {

struct Word {
  const char* text;
  RemoteCommandKind kind;
};
constexpr Word kWords[] = {
    {"demonstrate", RemoteCommandKind::kDemonstrate},
    {"stop", RemoteCommandKind::kStop},
    {"train", RemoteCommandKind::kTrain},
    {"run", RemoteCommandKind::kRun},
    {"pause", RemoteCommandKind::kPause},
    {"goal", RemoteCommandKind::kGoal},
    {"save", RemoteCommandKind::kSave},
    {"reset", RemoteCommandKind::kReset},
};

}  // namespace

const std::vector<std::string>& remote_command_words() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> out;
    for (const Word& w : kWords) out.emplace_back(w.text);
    return out;
  }();
  return words;
}

RemoteCommand parse_remote_command(const std::string& text) {
  std::istringstream in(text);
  std::string word;
  in >> word;
  std::string argument;
  std::getline(in >> std::ws, argument);
  while (!argument.empty() && (argument.back() == ' ' || argument.back() == '\t' ||
                               argument.back() == '\n' || argument.back() == '\r')) {
    argument.pop_back();
  }
  for (const Word& w : kWords) {
    if (word != w.text) continue;
    RemoteCommand command;
    command.kind = w.kind;
    if (w.kind == RemoteCommandKind::kSave) {
      require(!argument.empty(), "command 'save' needs a PATH, got '", text, "'");
      command.path = argument;
    } else {
      require(argument.empty(), "command '", word, "' takes no argument, got '", text, "'");
    }
    return command;
  }
  std::string known;
  for (const Word& w : kWords) known += std::string(known.empty() ? "" : "|") + w.text;
  throw InvalidInput(detail::concat("unknown command '", text, "' (known: ", known, ")"));
}

std::string to_string(const RemoteCommand& command) {
  for (const Word& w : kWords) {
    if (w.kind != command.kind) continue;
    return command.kind == RemoteCommandKind::kSave ? std::string(w.text) + " " + command.path
                                                    : std::string(w.text);
  }
  ILOSA_DEMAND(false);
  return {};
}

}  // namespace ilosa::transport
