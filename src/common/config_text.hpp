#pragma once
// The checks every config reader makes on a file's text before a YAML parser sees it. yaml-cpp
// accepts bytes that are not UTF-8 and turns a NUL byte into a stray 0xA0 byte, so a value read
// from such a file would later make the JSON library throw, far from the file and the line that
// caused it: the text is refused here, with the line and column.
#include <cstddef>
#include <string>

namespace ilosa {

/// Far above any config of this project (the largest is a few kB).
inline constexpr std::size_t kMaxConfigTextBytes = 1 << 20;

/// Throws InvalidInput naming `source`, the line and the column unless `text` is at most
/// kMaxConfigTextBytes long, is UTF-8 and holds no control character that YAML 1.2 forbids (any
/// C0 control but tab, line feed and carriage return; DEL).
void require_config_text(const std::string& text, const std::string& source);

/// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points above
/// U+10FFFF).
bool is_utf8(const std::string& text);

}  // namespace ilosa
