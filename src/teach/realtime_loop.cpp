#include "teach/realtime_loop.hpp"

#include <chrono>
#include <cstdio>

#include "common/errors.hpp"

namespace ilosa::teach {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRateWindowS = 1.0;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

RealtimeLoop::RealtimeLoop(session::TeachingSession& session, std::mutex& lock, double speed,
                           std::function<void()> after_tick)
    : session_(session), lock_(lock), speed_(speed), after_tick_(std::move(after_tick)) {
  require(std::isfinite(speed) && speed > 0 && speed <= 10, "--speed must be in (0, 10], got ",
          speed);
}

RealtimeLoop::~RealtimeLoop() { stop(); }

void RealtimeLoop::start() {
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void RealtimeLoop::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

LoopStats RealtimeLoop::stats() const {
  LoopStats s;
  s.real_time_factor = real_time_factor_.load();
  s.missed_deadlines = missed_.load();
  s.speed = speed_;
  s.running = thread_.joinable() && !stop_;
  return s;
}

void RealtimeLoop::run() {
  const double period_s = session_.policy_period_s() / speed_;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
  auto deadline = Clock::now();
  auto window_start = deadline;
  double window_sim_start = 0;
  {
    std::lock_guard<std::mutex> guard(lock_);
    window_sim_start = session_.view().time_s;
  }
  while (!stop_) {
    const auto tick_start = Clock::now();
    if (seconds_between(deadline, tick_start) > period_s) ++missed_;
    double sim_now = 0;
    {
      std::lock_guard<std::mutex> guard(lock_);
      try {
        session_.advance();
      } catch (const NumericalError& e) {
        // A diverged simulation: put robot and scene back rather than end the session.
        std::fprintf(stderr, "ilosa teach: the simulation diverged (%s); resetting\n", e.what());
        session_.input(session::SessionInput::make_command(session::SessionCommand::kReset));
      }
      if (after_tick_) after_tick_();
      sim_now = session_.view().time_s;
    }
    const auto now = Clock::now();
    const double window_s = seconds_between(window_start, now);
    if (window_s >= kRateWindowS) {
      real_time_factor_ = (sim_now - window_sim_start) / window_s;
      window_start = now;
      window_sim_start = sim_now;
    }
    deadline += period;
    if (seconds_between(deadline, now) > kRebaseS) {
      deadline = now;  // after a long tick (training): go on from here, do not race
      window_start = now;
      window_sim_start = sim_now;
    }
    std::this_thread::sleep_until(deadline);
  }
}

}  // namespace ilosa::teach
