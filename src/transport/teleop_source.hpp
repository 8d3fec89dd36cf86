#pragma once
// The person's input device as it arrives from outside the process (a SpaceNavigator through
// spacenav_node on ROS): a 3-D offset in [−1, 1]³ and two buttons, with the time it arrived.
#include <array>
#include <optional>

#include <Eigen/Core>

namespace ilosa::transport {

struct TeleopReading {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();  ///< each axis clamped to [−1, 1]
  double received_s = 0.0;                      ///< on the source's clock
};

struct ButtonReading {
  std::array<bool, 2> pressed = {false, false};
  double received_s = 0.0;
};

class TeleopSource {
 public:
  virtual ~TeleopSource() = default;
  TeleopSource(const TeleopSource&) = delete;
  TeleopSource& operator=(const TeleopSource&) = delete;

  /// The newest valid offset, nullopt before the first one.
  virtual std::optional<TeleopReading> latest_offset() = 0;
  /// The newest valid button state, nullopt before the first one; a button pressed at any time
  /// since the last call reads pressed (a short press between two reads is not lost).
  virtual std::optional<ButtonReading> latest_buttons() = 0;

 protected:
  TeleopSource() = default;
};

}  // namespace ilosa::transport
