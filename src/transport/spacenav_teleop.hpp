#pragma once
// A SpaceNavigator read directly (libspnav, spacenavd) as a TeleopSource: the mapping from the
// device's events to the session's teleoperation input u ∈ [−1, 1]³ and its two buttons, kept
// apart from the socket (spacenav_device.hpp) so that it is tested without a device.
//
// Axes as spacenav_node publishes /spacenav/offset (what the authors' node read): u = (z, −x, y)
// of the device's translation divided by the full scale (512, spacenav_node's), each axis
// clamped to [−1, 1]; then the method's dead-band: an axis below it reads as zero (a hand resting
// on the cap is not a correction). Buttons: 0 (left) labels the goal, 1 (right) pauses or resumes
// a run, as the buttons of /spacenav/joy do in `ilosa ros-node`.
#include <mutex>

#include "transport/teleop_source.hpp"

namespace ilosa::transport {

struct SpacenavOptions {
  /// The device's deflection that maps to |u| = 1 on an axis (spacenavd's units).
  double full_scale = 512.0;
  /// An axis with |u| below this reads as zero (the learner's feedback dead-band, 0.05).
  double dead_band = 0.05;
  /// A motion older than this reads as zero: spacenavd sends events only while the cap moves,
  /// and a released cap's last event is not always an exact zero (s).
  double hold_s = 0.5;
  /// Throws ilosa::InvalidInput naming the field.
  void validate() const;
};

/// u from one translation event (device axes x right, y up, z towards the user).
Eigen::Vector3d spacenav_offset(int x, int y, int z, const SpacenavOptions& options);

class SpacenavTeleop final : public TeleopSource {
 public:
  explicit SpacenavTeleop(SpacenavOptions options = {});

  /// A motion event at `now_s` (the caller's clock, the same as the front end's).
  void on_motion(int x, int y, int z, double now_s);
  /// A button event; `button` beyond the two used is ignored.
  void on_button(int button, bool pressed, double now_s);

  std::optional<TeleopReading> latest_offset() override;
  std::optional<ButtonReading> latest_buttons() override;
  /// latest_offset, zero once older than hold_s at `now_s`.
  Eigen::Vector3d offset_at(double now_s);

 private:
  SpacenavOptions options_;
  std::mutex mutex_;
  std::optional<TeleopReading> offset_;
  std::optional<ButtonReading> buttons_;
  std::array<bool, 2> pressed_since_read_ = {false, false};
};

}  // namespace ilosa::transport
