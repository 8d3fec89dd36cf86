#pragma once
// Who may steer the session: the first client (a tab, a script) that sends an input or command
// holds control until it has been silent for kControlTimeoutS (a closed tab lets go by itself);
// every other client watches read-only and is told so. And a flood guard: a client may send at
// most kMaxRequestsPerS requests per second (a token bucket), beyond which it is refused.
#include <string>

namespace ilosa::teach {

class ControlArbiter {
 public:
  static constexpr double kControlTimeoutS = 10.0;
  static constexpr double kMaxRequestsPerS = 200.0;
  static constexpr double kBurst = 100.0;

  enum class Verdict { kAccepted, kOtherHasControl, kTooManyRequests };

  /// A control request from `client` at time `now_s` (any monotonic clock).
  Verdict request(const std::string& client, double now_s);
  /// The client holding control ("" if none or timed out at `now_s`).
  std::string holder(double now_s) const;

 private:
  std::string holder_;
  double last_s_ = -1e300;
  double tokens_ = kBurst;
  double tokens_at_s_ = 0;
};

}  // namespace ilosa::teach
