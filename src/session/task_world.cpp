#include <utility>

#include "control/external_forces.hpp"
#include "session/session_world.hpp"

namespace ilosa::session {
namespace {

/// The person's hand on the TCP: a held force, and while dragging, a wrist that holds the
/// orientation with a rotational spring-damper (the compliant arm has no rotational stiffness).
class PersonHand final : public control::TcpWrenchSource {
 public:
  control::Vector6d wrench(const control::RobotState& state) override {
    control::Vector6d F = control::Vector6d::Zero();
    F.head<3>() = force_n_;
    if (holding_) {
      Eigen::Quaterniond error = Q_WE_ * state.Q_WE.inverse();
      if (error.w() < 0.0) error.coeffs() = -error.coeffs();  // the short way round
      const Eigen::AngleAxisd axis_angle(error);
      F.tail<3>() = kWristStiffnessNmPerRad * axis_angle.angle() * axis_angle.axis() -
                    kWristDampingNmsPerRad * state.V_WE.tail<3>();
    }
    return F;
  }
  Eigen::Vector3d force_n_ = Eigen::Vector3d::Zero();
  bool holding_ = false;
  Eigen::Quaterniond Q_WE_ = Eigen::Quaterniond::Identity();

 private:
  // As the scripted teacher's grip: firm enough to keep the tool upright against the arm's
  // gravity-compensated inertia, soft enough not to fight the hand force.
  static constexpr double kWristStiffnessNmPerRad = 5.0;
  static constexpr double kWristDampingNmsPerRad = 0.5;
};

class TaskWorld final : public SessionWorld {
 public:
  TaskWorld(std::unique_ptr<tasks::Task> task, control::SimbodyPanda& robot)
      : task_(std::move(task)), robot_(robot), hand_(std::make_shared<PersonHand>()) {
    robot_.add_tcp_wrench_source(hand_);
  }
  ~TaskWorld() override { robot_.clear_tcp_wrench_sources(); }

  void reset() override {
    hand_->holding_ = false;
    task_->reset(robot_);
  }
  void observe(const control::RobotState& state) override { task_->observe(state, robot_); }
  void set_hand_force(const Eigen::Vector3d& force_n) override { hand_->force_n_ = force_n; }
  void set_wrist(bool holding, const Eigen::Quaterniond& Q_WE) override {
    hand_->holding_ = holding;
    hand_->Q_WE_ = Q_WE.normalized();
  }
  const tasks::Task* task() const override { return task_.get(); }
  const control::SimbodyPanda& simulation() const override { return robot_; }

 private:
  std::unique_ptr<tasks::Task> task_;
  control::SimbodyPanda& robot_;
  std::shared_ptr<PersonHand> hand_;
};

}  // namespace

std::unique_ptr<SessionWorld> make_task_world(std::unique_ptr<tasks::Task> task,
                                              control::SimbodyPanda& robot) {
  return std::make_unique<TaskWorld>(std::move(task), robot);
}

}  // namespace ilosa::session
