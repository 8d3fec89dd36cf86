#include "ilosa/ros/stop_signals.hpp"

#include <csignal>

namespace ilosa::app {
namespace {
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop = true; }
}  // namespace

const std::atomic<bool>& stop_requested() {
  static const bool installed = [] {
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    return true;
  }();
  (void)installed;
  return g_stop;
}

}  // namespace ilosa::app
