#pragma once
// Forces the world applies at the TCP, evaluated once per control tick (zero-order hold, as a
// force sensor and the controller see them): a schedule, the paper's random pushes, and a
// teacher's hand that pulls the TCP towards a moving target like a person guiding the arm.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "control/robot.hpp"
#include "control/types.hpp"

namespace ilosa::control {

/// A wrench [force (N); moment (Nm)] in the base frame W acting at the TCP.
class TcpWrenchSource {
 public:
  virtual ~TcpWrenchSource() = default;
  TcpWrenchSource(const TcpWrenchSource&) = delete;
  TcpWrenchSource& operator=(const TcpWrenchSource&) = delete;
  /// The wrench at state.time_s; called once per control tick with increasing time.
  virtual Vector6d wrench(const RobotState& state) = 0;

 protected:
  TcpWrenchSource() = default;
};

/// Piecewise-constant wrenches: each segment acts on [start_s, end_s); overlapping ones add.
class ScheduledWrench final : public TcpWrenchSource {
 public:
  struct Segment {
    double start_s = 0.0;
    double end_s = 0.0;
    Vector6d F_W = Vector6d::Zero();
  };
  /// Throws ilosa::InvalidInput for a segment with end <= start or non-finite values.
  explicit ScheduledWrench(std::vector<Segment> segments);
  Vector6d wrench(const RobotState& state) override;

 private:
  std::vector<Segment> segments_;
};

/// Random pushes (ILoSA paper, Sec. V: N(10, 5) N per axis every 0.2 s): at the start of each
/// period every enabled axis draws a magnitude from N(mean, stddev) and, with random_sign, a
/// random sign; the force is held for `hold_s` of the period and is zero for the rest.
class RandomForceDisturbance final : public TcpWrenchSource {
 public:
  struct Options {
    double mean_n = 10.0;                            ///< mean of the per-axis magnitude (N)
    double stddev_n = 5.0;                           ///< standard deviation (N)
    double period_s = 0.2;                           ///< a new push every period
    double hold_s = 0.2;                             ///< how long each push lasts (<= period_s)
    bool random_sign = true;                         ///< push both ways along each axis
    Eigen::Vector3d axes = Eigen::Vector3d::Ones();  ///< 1 enables an axis of W, 0 disables it
    double start_s = 0.0;                            ///< no pushes before this time
    double end_s = std::numeric_limits<double>::infinity();  ///< nor after this one
    std::uint64_t seed = 1;                                  ///< the only source of randomness
    void validate() const;
  };
  explicit RandomForceDisturbance(const Options& options);
  Vector6d wrench(const RobotState& state) override;

 private:
  double standard_normal();
  double uniform01();
  Options options_;
  std::uint64_t rng_state_;
  long period_index_ = -1;
  Eigen::Vector3d force_W_ = Eigen::Vector3d::Zero();
};

/// A teacher's hand: a spring-damper from the TCP to a moving target point, force clipped to
/// max_force_n (a person cannot push arbitrarily hard).
class TeacherHand final : public TcpWrenchSource {
 public:
  struct Options {
    double stiffness_n_per_m = 300.0;  ///< hand-arm stiffness of a person guiding a robot
    double damping_ns_per_m = 30.0;
    double max_force_n = 60.0;
    void validate() const;
  };
  using Target = std::function<Eigen::Vector3d(double time_s)>;
  TeacherHand(Target target_W, const Options& options);
  Vector6d wrench(const RobotState& state) override;

 private:
  Target target_W_;
  Options options_;
};

}  // namespace ilosa::control
