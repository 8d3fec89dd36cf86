#include "transport/spacenav_teleop.hpp"

#include <cmath>

#include "common/errors.hpp"

namespace ilosa::transport {

void SpacenavOptions::validate() const {
  require(std::isfinite(full_scale) && full_scale > 0.0, "spacenav full_scale must be > 0, got ",
          full_scale);
  require(std::isfinite(dead_band) && dead_band >= 0.0 && dead_band < 1.0,
          "spacenav dead_band must be in [0, 1), got ", dead_band);
  require(std::isfinite(hold_s) && hold_s > 0.0, "spacenav hold_s must be > 0, got ", hold_s);
}

Eigen::Vector3d spacenav_offset(int x, int y, int z, const SpacenavOptions& options) {
  Eigen::Vector3d u(z, -x, y);
  u /= options.full_scale;
  for (int axis = 0; axis < 3; ++axis) {
    u[axis] = std::clamp(u[axis], -1.0, 1.0);
    if (std::abs(u[axis]) < options.dead_band) u[axis] = 0.0;
  }
  return u;
}

SpacenavTeleop::SpacenavTeleop(SpacenavOptions options) : options_(options) { options_.validate(); }

void SpacenavTeleop::on_motion(int x, int y, int z, double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  offset_ = TeleopReading{spacenav_offset(x, y, z, options_), now_s};
}

void SpacenavTeleop::on_button(int button, bool pressed, double now_s) {
  if (button < 0 || button > 1) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!buttons_) buttons_ = ButtonReading{};
  buttons_->pressed[static_cast<std::size_t>(button)] = pressed;
  buttons_->received_s = now_s;
  if (pressed) pressed_since_read_[static_cast<std::size_t>(button)] = true;
}

std::optional<TeleopReading> SpacenavTeleop::latest_offset() {
  std::lock_guard<std::mutex> lock(mutex_);
  return offset_;
}

std::optional<ButtonReading> SpacenavTeleop::latest_buttons() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!buttons_) return std::nullopt;
  ButtonReading reading = *buttons_;
  for (std::size_t i = 0; i < 2; ++i) reading.pressed[i] |= pressed_since_read_[i];
  pressed_since_read_ = {false, false};
  return reading;
}

Eigen::Vector3d SpacenavTeleop::offset_at(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!offset_ || now_s - offset_->received_s > options_.hold_s) return Eigen::Vector3d::Zero();
  return offset_->u;
}

}  // namespace ilosa::transport
