#pragma once
// The SpaceNavigator's socket: libspnav's connection to spacenavd (AF_UNIX), its events handed
// to a SpacenavTeleop. Opening fails, with the reason, when spacenavd does not answer (not
// installed, not running, no device): the front end then goes on without a 3-D mouse.
#include <memory>
#include <string>

#include "transport/spacenav_teleop.hpp"

namespace ilosa::transport {

class SpacenavDevice {
 public:
  /// The device, or null with `why_not` set when spacenavd does not answer.
  static std::unique_ptr<SpacenavDevice> open(std::string& why_not);
  ~SpacenavDevice();
  SpacenavDevice(const SpacenavDevice&) = delete;
  SpacenavDevice& operator=(const SpacenavDevice&) = delete;

  /// Hands every pending event to `teleop` (never blocks); the number handed.
  int pump(SpacenavTeleop& teleop, double now_s);

 private:
  SpacenavDevice() = default;
};

}  // namespace ilosa::transport
