#pragma once
// A JSON value quoted in an error message. nlohmann::json::dump throws on a string that is not
// UTF-8, and dumping a whole document into a message makes it unreadable; and as an argument of
// ilosa::require, a dump() would run on every check, not only on the failing one.
#include <cstddef>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace ilosa {

/// Streams as the value's compact JSON text, formatted only when streamed, so that
/// `require(ok, "got ", JsonText(value))` costs nothing while `ok` holds. Bytes that are not UTF-8
/// show as U+FFFD; text past kMaxBytes is cut (at a character boundary) and marked with "…".
class JsonText {
 public:
  static constexpr std::size_t kMaxBytes = 200;
  explicit JsonText(const nlohmann::json& value) : value_(value) {}

  std::string str() const {
    std::string text = value_.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (text.size() <= kMaxBytes) return text;
    std::size_t cut = kMaxBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return text.substr(0, cut) + "\u2026";
  }
  friend std::ostream& operator<<(std::ostream& out, const JsonText& quoted) {
    return out << quoted.str();
  }

 private:
  const nlohmann::json& value_;
};

}  // namespace ilosa
