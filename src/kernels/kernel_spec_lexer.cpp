#include "kernels/kernel_spec_lexer.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "common/errors.hpp"

namespace ilosa::kernels {

std::string describe(const Token& token) {
  return token.kind == TokenKind::kEnd ? std::string("the end of the spec")
                                       : "'" + token.text + "'";
}

Lexer::Lexer(std::string spec) : spec_(std::move(spec)) { current_ = scan(); }

Token Lexer::next() {
  Token token = current_;
  current_ = scan();
  return token;
}

Token Lexer::scan() {
  while (cursor_ < spec_.size() && std::isspace(static_cast<unsigned char>(spec_[cursor_]))) {
    ++cursor_;
  }
  Token token;
  token.position = cursor_;
  if (cursor_ >= spec_.size()) return token;
  const char c = spec_[cursor_];
  auto single = [&](TokenKind kind) {
    token.kind = kind;
    token.text = std::string(1, c);
    ++cursor_;
    return token;
  };
  switch (c) {
    case '(':
      return single(TokenKind::kOpenParen);
    case ')':
      return single(TokenKind::kCloseParen);
    case '[':
      return single(TokenKind::kOpenBracket);
    case ']':
      return single(TokenKind::kCloseBracket);
    case ',':
      return single(TokenKind::kComma);
    case '=':
      return single(TokenKind::kEquals);
    case '+':
      return single(TokenKind::kPlus);
    case '*':
      return single(TokenKind::kStar);
    default:
      break;
  }
  if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
    const std::size_t start = cursor_;
    while (cursor_ < spec_.size() && (std::isalnum(static_cast<unsigned char>(spec_[cursor_])) ||
                                      spec_[cursor_] == '_' || spec_[cursor_] == '-')) {
      ++cursor_;
    }
    token.kind = TokenKind::kName;
    token.text = spec_.substr(start, cursor_ - start);
    return token;
  }
  if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-') {
    const char* begin = spec_.c_str() + cursor_;
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(value)) {
      throw InvalidInput(
          detail::concat("kernel spec '", spec_, "': malformed number at position ", cursor_ + 1));
    }
    token.kind = TokenKind::kNumber;
    token.number = value;
    token.text = std::string(begin, static_cast<const char*>(end));
    cursor_ += static_cast<std::size_t>(end - begin);
    return token;
  }
  throw InvalidInput(detail::concat("kernel spec '", spec_, "': unexpected character '", c,
                                    "' at position ", cursor_ + 1));
}

}  // namespace ilosa::kernels
