#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "transport/remote_command.hpp"

namespace ilosa::transport {
namespace {

TEST(RemoteCommand, EveryWordRoundTrips) {
  for (const std::string& word : remote_command_words()) {
    const std::string text = word == "save" ? "save /tmp/model.json" : word;
    EXPECT_EQ(to_string(parse_remote_command(text)), text);
  }
  EXPECT_EQ(parse_remote_command("save  /tmp/a b.json \n").path, "/tmp/a b.json");
  EXPECT_EQ(parse_remote_command("goal").kind, RemoteCommandKind::kGoal);
}

TEST(RemoteCommand, BadTextIsRefusedNamingIt) {
  EXPECT_THROW(
      {
        try {
          parse_remote_command("fly");
        } catch (const InvalidInput& e) {
          EXPECT_STREQ(e.what(),
                       "unknown command 'fly' (known: demonstrate|stop|train|run|pause|goal|save|"
                       "reset)");
          throw;
        }
      },
      InvalidInput);
  EXPECT_THROW(parse_remote_command("save"), InvalidInput);
  EXPECT_THROW(parse_remote_command("train now"), InvalidInput);
  EXPECT_THROW(parse_remote_command(""), InvalidInput);
}

TEST(RemoteCommand, APathWithALineBreakIsRefusedNotCut) {
  // The text after a line break used to be dropped: "save a\nb.json" saved to "a".
  EXPECT_THROW(parse_remote_command("save a\nb.json"), InvalidInput);
  EXPECT_THROW(parse_remote_command(std::string("save a\0b.json", 14)), InvalidInput);
  EXPECT_EQ(parse_remote_command("\tsave   /tmp/a b.json\r\n").path, "/tmp/a b.json");
  EXPECT_THROW(parse_remote_command("train\nnow"), InvalidInput);
}

}  // namespace
}  // namespace ilosa::transport
