#include "transport/spacenav_device.hpp"

#include <spnav.h>

namespace ilosa::transport {

std::unique_ptr<SpacenavDevice> SpacenavDevice::open(std::string& why_not) {
  // libspnav keeps one connection per process; spnav_open fails when spacenavd's socket
  // (/var/run/spnav.sock) does not answer.
  if (spnav_open() == -1) {
    why_not = "spacenavd does not answer (is it installed and running, with a device plugged in?)";
    return nullptr;
  }
  why_not.clear();
  return std::unique_ptr<SpacenavDevice>(new SpacenavDevice());
}

SpacenavDevice::~SpacenavDevice() { spnav_close(); }

int SpacenavDevice::pump(SpacenavTeleop& teleop, double now_s) {
  int handed = 0;
  spnav_event event;
  while (spnav_poll_event(&event) != 0) {
    if (event.type == SPNAV_EVENT_MOTION) {
      teleop.on_motion(event.motion.x, event.motion.y, event.motion.z, now_s);
    } else if (event.type == SPNAV_EVENT_BUTTON) {
      teleop.on_button(event.button.bnum, event.button.press != 0, now_s);
    }
    ++handed;
  }
  return handed;
}

}  // namespace ilosa::transport
