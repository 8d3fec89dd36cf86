#pragma once
// A SpaceNavigator on this machine as an input of the browser session (`ilosa teach`): when
// spacenavd answers, a thread reads the device every 10 ms and sends what changed to the
// session as client "spacenav" (the same control rules as a tab): the offset as teleoperation,
// button 0 as the goal label, button 1 as pause / resume. When spacenavd does not answer, it is
// skipped and says why.
#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "teach/teach_server.hpp"

namespace ilosa::teach {

class SpacenavInput {
 public:
  /// Starts reading if spacenavd answers; `message` says what happened (for the console).
  SpacenavInput(TeachServer& server, std::string& message);
  ~SpacenavInput();
  SpacenavInput(const SpacenavInput&) = delete;
  SpacenavInput& operator=(const SpacenavInput&) = delete;
  bool active() const { return thread_.joinable(); }

 private:
  TeachServer& server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ilosa::teach
