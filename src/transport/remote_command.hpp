#pragma once
// The session commands a remote front end accepts (`ilosa ros-ctl demonstrate|stop|train|run|
// pause|goal|save PATH|reset`), parsed from their text form, and the source they arrive from.
#include <string>
#include <vector>

namespace ilosa::transport {

enum class RemoteCommandKind { kDemonstrate, kStop, kTrain, kRun, kPause, kGoal, kSave, kReset };

struct RemoteCommand {
  RemoteCommandKind kind = RemoteCommandKind::kStop;
  std::string path;  ///< kSave only: where the model goes
};

/// Parses "demonstrate", "save /tmp/m.json", …; throws ilosa::InvalidInput naming the text (an
/// unknown word, a missing or superfluous argument).
RemoteCommand parse_remote_command(const std::string& text);
/// The text form parse_remote_command() reads back.
std::string to_string(const RemoteCommand& command);
/// The command words, in the order of the usage line.
const std::vector<std::string>& remote_command_words();

class CommandSource {
 public:
  virtual ~CommandSource() = default;
  CommandSource(const CommandSource&) = delete;
  CommandSource& operator=(const CommandSource&) = delete;

  /// The commands that arrived since the last call, oldest first (invalid ones were logged and
  /// dropped by the source).
  virtual std::vector<RemoteCommand> take_pending() = 0;
  /// Tells the sender(s) the session's state and the outcome of the commands so far (one JSON
  /// object as text; keys in docs/ros.md).
  virtual void report(const std::string& status_json) = 0;

 protected:
  CommandSource() = default;
};

}  // namespace ilosa::transport
