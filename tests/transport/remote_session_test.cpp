// The remote front end on a fake link (no ROS): a demonstration goes out as zero stiffness, a
// stale state pauses a run and sends nothing, commands answer through the command source, and
// the robot gets a hold at the end.
#include <deque>

#include <gtest/gtest.h>

#include "session/recording.hpp"
#include "transport/remote_session.hpp"

namespace ilosa::transport {
namespace {

class FakeLink final : public RobotLink {
 public:
  std::optional<RobotSample> latest_state() override { return sample; }
  bool wait_for_state(double) override { return sample.has_value(); }
  void send_command(const control::ImpedanceCommand& command) override { sent.push_back(command); }
  double now_s() const override { return now; }

  void measure(const Eigen::Vector3d& p) {
    RobotSample s;
    s.state.p_WE_m = p;
    s.state.Q_WE = Eigen::Quaterniond(0, 1, 0, 0);
    s.state.q_rad << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
    s.has_joints = true;
    s.received_s = now;
    s.sequence = sample ? sample->sequence + 1 : 1;
    sample = s;
  }
  std::optional<RobotSample> sample;
  std::vector<control::ImpedanceCommand> sent;
  double now = 100.0;
};

class FakeCommands final : public CommandSource {
 public:
  std::vector<RemoteCommand> take_pending() override {
    std::vector<RemoteCommand> out(pending.begin(), pending.end());
    pending.clear();
    return out;
  }
  void report(const std::string& status_json) override { reports.push_back(status_json); }
  std::deque<RemoteCommand> pending;
  std::vector<std::string> reports;
};

struct Fixture {
  Fixture() : session(session::make_external_session(session::SessionSetup{})) {
    options.guard.stale_timeout_s = 0.1;
    front =
        std::make_unique<RemoteSession>(*session, link, nullptr, &commands, options,
                                        [this](const std::string& line) { log.push_back(line); });
  }
  void step(const Eigen::Vector3d& p) {
    link.now += 0.01;
    link.measure(p);
    front->turn();
  }
  void command(const std::string& text) { commands.pending.push_back(parse_remote_command(text)); }

  FakeLink link;
  FakeCommands commands;
  RemoteSessionOptions options;
  std::unique_ptr<session::TeachingSession> session;
  std::unique_ptr<RemoteSession> front;
  std::vector<std::string> log;
};

TEST(RemoteSession, ADemonstrationMakesTheControllerPassive) {
  Fixture f;
  f.step(Eigen::Vector3d(0.4, 0, 0.3));
  ASSERT_EQ(f.link.sent.size(), 1u);
  EXPECT_GT(f.link.sent.back().stiffness.minCoeff(), 0.0) << "idle holds";
  f.command("demonstrate");
  f.step(Eigen::Vector3d(0.4, 0, 0.3));
  EXPECT_TRUE(f.link.sent.back().stiffness.isZero());
  EXPECT_EQ(f.link.sent.back().k_ns_nm_per_rad, 0.0);
  EXPECT_NE(f.commands.reports.back().find("\"phase\":\"demonstrate\""), std::string::npos);
}

TEST(RemoteSession, RefusedCommandsAreReportedAndChangeNothing) {
  Fixture f;
  f.step(Eigen::Vector3d(0.4, 0, 0.3));
  f.command("train");  // nothing demonstrated yet
  f.step(Eigen::Vector3d(0.4, 0, 0.3));
  EXPECT_EQ(f.front->stats().refused_commands, 1);
  EXPECT_NE(f.commands.reports.back().find("\"error\":\"train"), std::string::npos)
      << f.commands.reports.back();
  EXPECT_EQ(f.session->phase(), session::Phase::kIdle);
}

TEST(RemoteSession, AStaleStatePausesTheRunAndSendsNothing) {
  Fixture f;
  f.command("demonstrate");
  for (int k = 0; k < 200; ++k) f.step(Eigen::Vector3d(0.4 + 0.0006 * k, 0, 0.3));
  f.command("stop");
  f.command("train");
  f.step(Eigen::Vector3d(0.52, 0, 0.3));
  f.command("run");
  f.step(Eigen::Vector3d(0.52, 0, 0.3));
  ASSERT_EQ(f.session->phase(), session::Phase::kRun);
  const std::size_t sent = f.link.sent.size();
  f.link.now += 0.2;  // no pose for 0.2 s
  f.front->turn();
  EXPECT_EQ(f.session->phase(), session::Phase::kPaused);
  EXPECT_EQ(f.front->stats().stale_pauses, 1);
  EXPECT_EQ(f.link.sent.size(), sent) << "nothing is sent on a stale state";
  f.step(Eigen::Vector3d(0.52, 0, 0.3));  // fresh again: paused until someone resumes
  EXPECT_EQ(f.session->phase(), session::Phase::kPaused);
  for (const control::ImpedanceCommand& c : f.link.sent) {
    EXPECT_TRUE(c.p_WD.allFinite() && c.stiffness.allFinite());
  }
}

TEST(RemoteSession, EveryCommandAnswersANewMeasurement) {
  // The robot's poses arrive more slowly than the learner's rate: a turn that finds no new pose
  // sends nothing, and the next pose is answered in the turn it arrives in.
  Fixture f;
  f.step(Eigen::Vector3d(0.4, 0, 0.3));
  ASSERT_EQ(f.link.sent.size(), 1u);
  f.link.now += 0.011;  // a period has passed, but no new pose
  f.front->turn();
  EXPECT_EQ(f.link.sent.size(), 1u) << "a tick on a pose already answered";
  f.link.now += 0.004;
  f.link.measure(Eigen::Vector3d(0.41, 0, 0.3));
  f.front->turn();
  ASSERT_EQ(f.link.sent.size(), 2u) << "the new pose waited for another period";
  EXPECT_EQ(f.session->view().tick, 2);
}

TEST(RemoteSession, TheLearnersPeriodIsMeasuredOnTheRobotsClock) {
  // The robot stamps its poses 1 ms apart, but they arrive 1.2 ms apart (a backlog): the learner
  // still steps every 10 ms of the robot's time, and the session's time is the robot's.
  Fixture f;
  const double start = f.link.now;
  for (int k = 0; k <= 20; ++k) {
    f.link.now = start + 0.0012 * k;
    f.link.measure(Eigen::Vector3d(0.4, 0, 0.3));
    f.link.sample->stamp_s = 1000.0 + 0.001 * k;
    f.front->turn();
  }
  EXPECT_EQ(f.front->stats().ticks, 3) << "at the poses stamped 0, 10 and 20 ms";
  EXPECT_NEAR(f.session->view().time_s, 0.020, 1e-9);
}

TEST(RemoteSession, FinishSendsAHoldAtTheLastPose) {
  Fixture f;
  f.command("demonstrate");
  f.step(Eigen::Vector3d(0.41, 0.02, 0.3));
  f.front->finish();
  EXPECT_EQ(f.link.sent.back().p_WD, Eigen::Vector3d(0.41, 0.02, 0.3));
  EXPECT_GT(f.link.sent.back().stiffness.minCoeff(), 0.0);
  EXPECT_TRUE(f.session->log().ended());
}

}  // namespace
}  // namespace ilosa::transport
