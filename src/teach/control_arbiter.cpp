#include "teach/control_arbiter.hpp"

#include <algorithm>

namespace ilosa::teach {

ControlArbiter::Verdict ControlArbiter::request(const std::string& client, double now_s) {
  if (holder(now_s) != client) {
    if (!holder(now_s).empty()) return Verdict::kOtherHasControl;
    holder_ = client;
    tokens_ = kBurst;
    tokens_at_s_ = now_s;
  }
  tokens_ = std::min(kBurst, tokens_ + (now_s - tokens_at_s_) * kMaxRequestsPerS);
  tokens_at_s_ = now_s;
  last_s_ = now_s;
  if (tokens_ < 1.0) return Verdict::kTooManyRequests;
  tokens_ -= 1.0;
  return Verdict::kAccepted;
}

std::string ControlArbiter::holder(double now_s) const {
  return now_s - last_s_ <= kControlTimeoutS ? holder_ : std::string();
}

}  // namespace ilosa::teach
