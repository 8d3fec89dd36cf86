#include "teach/spacenav_input.hpp"

#include <chrono>
#include <iostream>

#include "transport/spacenav_device.hpp"
#include "transport/teleop_inputs.hpp"

namespace ilosa::teach {
namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(10);

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

SpacenavInput::SpacenavInput(TeachServer& server, std::string& message) : server_(server) {
  std::string why_not;
  std::shared_ptr<transport::SpacenavDevice> device = transport::SpacenavDevice::open(why_not);
  if (!device) {
    message = "no 3-D mouse: " + why_not + "; the keys correct";
    return;
  }
  message = "3-D mouse: reading the SpaceNavigator through spacenavd";
  thread_ = std::thread([this, device] {
    transport::SpacenavTeleop teleop;
    transport::TeleopInputs inputs;
    std::string last_error;
    while (!stop_) {
      const double now = steady_s();
      device->pump(teleop, now);
      const std::vector<session::SessionInput> in =
          inputs.take(teleop.offset_at(now), teleop.latest_buttons());
      std::string error;
      if (!in.empty() && !server_.local_input("spacenav", in, error) && error != last_error) {
        std::cerr << "ilosa teach: 3-D mouse input refused: " << error << std::endl;
      }
      last_error = error;
      std::this_thread::sleep_for(kPollPeriod);
    }
  });
}

SpacenavInput::~SpacenavInput() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

}  // namespace ilosa::teach
