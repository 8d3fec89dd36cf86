#include "transport/remote_command.hpp"

#include <algorithm>

#include "common/errors.hpp"
#include "session/session_input.hpp"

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
  // The word, then everything after it (a path may hold spaces) without the surrounding white
  // space; a line break inside is kept, so that the path check refuses it rather than the rest
  // of the text being dropped.
  constexpr const char* kSpace = " \t\n\r\f\v";
  const std::size_t word_begin = std::min(text.find_first_not_of(kSpace), text.size());
  const std::size_t word_end = std::min(text.find_first_of(kSpace, word_begin), text.size());
  const std::string word = text.substr(word_begin, word_end - word_begin);
  std::string argument;
  const std::size_t argument_begin = text.find_first_not_of(kSpace, word_end);
  if (argument_begin != std::string::npos)
    argument = text.substr(argument_begin, text.find_last_not_of(kSpace) - argument_begin + 1);
  for (const Word& w : kWords) {
    if (word != w.text) continue;
    RemoteCommand command;
    command.kind = w.kind;
    if (w.kind == RemoteCommandKind::kSave) {
      require(!argument.empty(), "command 'save' needs a PATH, got '", text, "'");
      session::require_printable_path(argument, "command 'save'");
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
