#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "session/recording.hpp"
#include "session/teaching_session.hpp"
#include "session_test_support.hpp"

namespace ilosa::session {
namespace {

using testing::model_text;

// A robot whose state arrives from outside, as the ROS node receives it: here a person's hand
// that moves the TCP along x at 5 cm/s while the arm is compliant, and an arm that moves a
// tenth of the way to the commanded attractor per tick otherwise.
class ExternalArm {
 public:
  control::RobotState state() const { return state_; }
  void follow(const TickOutput& out, double dt) {
    state_.time_s += dt;
    if (out.mode == control::ControlMode::kKinesthetic) {
      state_.p_WE_m.x() += 0.05 * dt;
    } else {
      state_.p_WE_m += 0.1 * (out.command.p_WD - state_.p_WE_m);
    }
    state_.q_rad(0) = std::atan2(state_.p_WE_m.y(), state_.p_WE_m.x());
  }

 private:
  control::RobotState state_ = [] {
    control::RobotState s;
    s.p_WE_m = {0.35, 0.0, 0.4};
    s.Q_WE = Eigen::Quaterniond(0, 1, 0, 0);
    s.gripper_width_m = 0.08;
    return s;
  }();
};

void steps(TeachingSession& s, ExternalArm& arm, int n, TickOutput* last = nullptr) {
  for (int i = 0; i < n; ++i) {
    const TickOutput out = s.step(arm.state());
    arm.follow(out, s.policy_period_s());
    if (last) *last = out;
  }
}

TEST(ExternalSession, StateInCommandOutAndReplayBitForBit) {
  SessionSetup setup;
  setup.external_robot = true;
  auto s = make_external_session(setup);
  EXPECT_EQ(s->robot(), nullptr);
  ExternalArm arm;
  TickOutput out;
  steps(*s, arm, 3, &out);
  EXPECT_EQ(out.mode, control::ControlMode::kImpedance);
  EXPECT_TRUE(out.command.p_WD.isApprox(Eigen::Vector3d(0.35, 0, 0.4)));

  // A real hand moves a real arm: the session refuses a simulated hand force.
  try {
    s->input(SessionInput::hand_force({1, 0, 0}));
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("hand_force"), std::string::npos);
  }

  s->input(SessionInput::make_command(SessionCommand::kDemonstrate));
  steps(*s, arm, 200, &out);
  EXPECT_EQ(out.mode, control::ControlMode::kKinesthetic);
  s->input(SessionInput::make_command(SessionCommand::kStop));
  ASSERT_EQ(s->demonstrations().size(), 1u);
  EXPECT_EQ(s->demonstrations()[0].time_s.size(), 20);
  s->input(SessionInput::make_command(SessionCommand::kTrain));
  s->input(SessionInput::make_command(SessionCommand::kRun));
  steps(*s, arm, 20, &out);
  // The policy holds the arm near the demonstration's end (0.45, 0, 0.4), stiffly.
  EXPECT_LT((out.command.p_WD - Eigen::Vector3d(0.45, 0, 0.4)).norm(), 0.02);
  EXPECT_GT(out.command.stiffness(0), 100.0);
  s->input(SessionInput::teleop({0, 0.7, 0}));
  steps(*s, arm, 10);
  s->input(SessionInput::teleop({0, 0, 0}));
  steps(*s, arm, 10);
  s->finish_log();
  EXPECT_GT(s->learner()->counters().feedback_steps, 5);

  const std::string dir = testing::temp_path("external");
  write_recording_setup(dir, setup);
  write_recording_state(dir, *s);
  auto replayed = replay_recording(dir);
  EXPECT_EQ(replayed->tick(), s->tick());
  EXPECT_EQ(model_text(*replayed), model_text(*s));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ilosa::session
