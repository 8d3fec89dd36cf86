#pragma once
// The two kinds of failure (docs/architecture.md, "Errors"):
//  * bad user input (a config, a file, a command-line value) throws ilosa::InvalidInput with a
//    message that names the field and the offending value;
//  * a broken internal invariant aborts through ILOSA_DEMAND, since no caller can recover.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ilosa {

/// Bad input from a user: a file, a config, a spec string, a command-line value.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A numerical failure the caller may handle (e.g. a matrix that is not positive definite).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << parts);
  return out.str();
}
[[noreturn]] inline void demand_failed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "ilosa: internal invariant violated: %s at %s:%d\n", condition, file, line);
  std::abort();
}
}  // namespace detail

/// Throws InvalidInput unless `condition` holds; the message parts are streamed together.
template <typename... Parts>
void require(bool condition, const Parts&... message_parts) {
  if (!condition) throw InvalidInput(detail::concat(message_parts...));
}

}  // namespace ilosa

/// Aborts with the condition's text when an internal invariant does not hold (never for input).
#define ILOSA_DEMAND(condition)       \
  ((condition) ? static_cast<void>(0) \
               : ::ilosa::detail::demand_failed(#condition, __FILE__, __LINE__))
