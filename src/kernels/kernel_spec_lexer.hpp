#pragma once
// Tokens of the kernel spec grammar (kernel_registry.hpp).
#include <cstddef>
#include <string>

namespace ilosa::kernels {

enum class TokenKind {
  kName,
  kNumber,
  kOpenParen,
  kCloseParen,
  kOpenBracket,
  kCloseBracket,
  kComma,
  kEquals,
  kPlus,
  kStar,
  kEnd
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string text;          ///< the characters of the token
  double number = 0;         ///< for kNumber
  std::size_t position = 0;  ///< 0-based offset in the spec
};

/// "'rbf'", "')'", "the end of the spec", for error messages.
std::string describe(const Token& token);

class Lexer {
 public:
  explicit Lexer(std::string spec);
  const Token& peek() const { return current_; }
  Token next();

 private:
  Token scan();
  std::string spec_;
  std::size_t cursor_ = 0;
  Token current_;
};

}  // namespace ilosa::kernels
