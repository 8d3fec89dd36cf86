#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "session/session_input.hpp"

namespace ilosa::session {
namespace {

std::string message_of(const SessionInput& in) {
  try {
    in.validate();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(SessionInput, CommandNamesRoundTrip) {
  for (const char* name :
       {"demonstrate", "stop", "train", "run", "pause", "reset", "save", "undo-last-round"}) {
    EXPECT_EQ(command_name(parse_command(name)), std::string(name));
  }
}

TEST(SessionInput, UnknownCommandNamesTheFieldAndValue) {
  try {
    parse_command("fly", "command");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("command"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'fly'"), std::string::npos);
  }
}

TEST(SessionInput, RejectsValuesOutOfRangeNamingThem) {
  EXPECT_NE(message_of(SessionInput::teleop({0, 1.5, 0})).find("teleop"), std::string::npos);
  EXPECT_EQ(message_of(SessionInput::teleop({-1, 1, 0.5})), "");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(SessionInput::hand_force({nan, 0, 0})).find("hand_force"),
            std::string::npos);
  EXPECT_NE(message_of(SessionInput::hand_force({0, 0, 150})).find("hand_force"),
            std::string::npos);
  EXPECT_EQ(message_of(SessionInput::hand_force({0, 0, 30})), "");
  EXPECT_NE(message_of(SessionInput::gripper(0.1)).find("gripper"), std::string::npos);
  EXPECT_NE(message_of(SessionInput::make_command(SessionCommand::kSave)).find("path"),
            std::string::npos);
  EXPECT_EQ(message_of(SessionInput::make_command(SessionCommand::kSave, "m.json")), "");
}

TEST(SessionInput, RefusesASavePathWithAControlCharacter) {
  // Found by teach_api_fuzzer: POST /api/command took {"command": "save", "path": "a\nb"}, and
  // the recording's event log could then not be read back (an unterminated quote); a NUL would
  // have saved to "a".
  for (const std::string& path : {std::string("a\nb.json"), std::string("a\0b.json", 8),
                                  std::string("\tm.json"), std::string("m\x7f.json")}) {
    EXPECT_NE(message_of(SessionInput::make_command(SessionCommand::kSave, path))
                  .find("control character"),
              std::string::npos)
        << path;
  }
  EXPECT_EQ(message_of(SessionInput::make_command(SessionCommand::kSave, "out/m, final é.json")),
            "");
}

}  // namespace
}  // namespace ilosa::session
