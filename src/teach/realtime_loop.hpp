#pragma once
// Steps a teaching session with its in-process (simulated) robot against the wall clock: one
// tick (a policy period, ten 1 ms physics steps) every period / speed, measuring the real-time
// factor and counting the ticks that started more than a period late. A tick that blocks for
// long (training runs inside a `train` command) moves the clock on instead of racing to catch up.
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>

#include "session/teaching_session.hpp"
#include "teach/api_requests.hpp"

namespace ilosa::teach {

class RealtimeLoop {
 public:
  /// `lock` guards every call into `session`; `after_tick` runs (under the lock) after each tick.
  RealtimeLoop(session::TeachingSession& session, std::mutex& lock, double speed,
               std::function<void()> after_tick = nullptr);
  ~RealtimeLoop();
  RealtimeLoop(const RealtimeLoop&) = delete;
  RealtimeLoop& operator=(const RealtimeLoop&) = delete;

  void start();
  void stop();
  /// Consistent without the session's lock.
  LoopStats stats() const;

  /// Behind by more than this, the loop restarts its clock instead of catching up (s).
  static constexpr double kRebaseS = 0.25;

 private:
  void run();

  session::TeachingSession& session_;
  std::mutex& lock_;
  double speed_;
  std::function<void()> after_tick_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<double> real_time_factor_{0.0};
  std::atomic<long> missed_{0};
};

}  // namespace ilosa::teach
