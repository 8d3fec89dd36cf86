// The text checks every config reader makes before its YAML parser runs, and how JSON values are
// quoted in error messages.
#include "common/config_text.hpp"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/errors.hpp"
#include "common/json_text.hpp"

namespace ilosa {
namespace {

using ::testing::ThrowsMessage;

TEST(ConfigText, AcceptsUtf8WithTabsAndLineEnds) {
  EXPECT_NO_THROW(require_config_text("name: \xc3\xa9t\xc3\xa9\r\n\tx: 1\n", "a.yaml"));
  EXPECT_NO_THROW(require_config_text("", "empty.yaml"));
}

TEST(ConfigText, RefusesBytesThatAreNotUtf8AtTheirLineAndColumn) {
  EXPECT_THAT([] { require_config_text("a: 1\nb: x\xff\n", "bad.yaml"); },
              ThrowsMessage<InvalidInput>(
                  "bad.yaml: line 2 column 5: byte 0xff is not UTF-8 (save the file as UTF-8)"));
  // An overlong form of '/', a surrogate and a sequence cut by the end of the text.
  EXPECT_THROW(require_config_text("\xc0\xaf", "s"), InvalidInput);
  EXPECT_THROW(require_config_text("\xed\xa0\x80", "s"), InvalidInput);
  EXPECT_THROW(require_config_text("x\xe2\x82", "s"), InvalidInput);
}

// yaml-cpp turns "\x01\x00_" into the bytes 0x01 0xA0, which is not UTF-8: such a text must not
// reach it (fuzz/regressions/experiment_config holds the input that found this).
TEST(ConfigText, RefusesControlCharactersThatYamlForbids) {
  EXPECT_THAT(
      [] { require_config_text(std::string("a: 1\nmax_\x01\0_rounds: 1\n", 20), "c.yaml"); },
      ThrowsMessage<InvalidInput>(
          "c.yaml: line 2 column 5: control character 0x01 is not allowed in a config"));
  EXPECT_THROW(require_config_text(std::string("a\0", 2), "nul.yaml"), InvalidInput);
  EXPECT_THROW(require_config_text("a: \x7f", "del.yaml"), InvalidInput);
  EXPECT_THROW(require_config_text("a: \x1b[31m", "escape.yaml"), InvalidInput);
}

TEST(ConfigText, RefusesTextLargerThanTheLimit) {
  EXPECT_NO_THROW(require_config_text(std::string(kMaxConfigTextBytes, ' '), "l.yaml"));
  EXPECT_THAT([] { require_config_text(std::string(kMaxConfigTextBytes + 1, ' '), "l.yaml"); },
              ThrowsMessage<InvalidInput>(::testing::HasSubstr("larger than the limit")));
}

TEST(ConfigText, IsUtf8) {
  EXPECT_TRUE(is_utf8("plain \xe2\x80\xa6 \xf0\x9f\xa4\x96"));
  EXPECT_FALSE(is_utf8("\x80"));
  EXPECT_FALSE(is_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
}

TEST(JsonText, ShowsBytesThatAreNotUtf8AsReplacementCharacters) {
  const nlohmann::json value = std::string(
      "a\xff"
      "b");
  EXPECT_THROW(static_cast<void>(value.dump()), nlohmann::json::type_error);
  EXPECT_EQ(JsonText(value).str(),
            "\"a\xef\xbf\xbd"
            "b\"");
  // Formatted only when the check fails: a passing check never touches the value's text.
  EXPECT_NO_THROW(require(true, "got ", JsonText(value)));
  EXPECT_THAT([&] { require(false, "got ", JsonText(value)); },
              ThrowsMessage<InvalidInput>("got \"a\xef\xbf\xbd"
                                          "b\""));
}

TEST(JsonText, CutsALongValueAtACharacterBoundary) {
  const nlohmann::json value = std::string(JsonText::kMaxBytes - 2, 'x') + "\xc3\xa9\xc3\xa9";
  const std::string text = JsonText(value).str();
  // '"' + 198 x + "é" would end at byte 201: the cut goes before the é, not through it.
  EXPECT_EQ(text, "\"" + std::string(JsonText::kMaxBytes - 2, 'x') + "\xe2\x80\xa6");
  EXPECT_TRUE(is_utf8(text));
  EXPECT_EQ(JsonText(nlohmann::json{1, 2}).str(), "[1,2]");
}

}  // namespace
}  // namespace ilosa
