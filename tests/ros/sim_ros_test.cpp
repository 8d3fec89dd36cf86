// `ilosa sim-ros` on its topics, against its own roscore: it holds the start pose, follows an
// /equilibrium_pose with the /stiffness it is given (pulling the plug out of its socket takes
// more than the default stiffness), drops malformed messages without moving, becomes
// guidable by the hand with zero stiffness, and reports its timing. One test, so that one
// roscore start serves all the checks.
#include <signal.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "ros/ros_runtime.hpp"
#include "ros_test_harness.hpp"
#include "ros_topic_probe.hpp"

namespace ilosa::test {
namespace {

nlohmann::json last_json_line(const std::string& log) {
  const std::size_t begin = log.rfind("\n{");
  const std::string line = log.substr(begin == std::string::npos ? 0 : begin + 1);
  return nlohmann::json::parse(line.substr(0, line.find('\n')));
}

TEST(SimRos, FollowsTheControllerTopicsAndDropsBadMessages) {
  RosMaster master;
  ChildProcess sim({ilosa_program(), "sim-ros", "--task", "unplug", "--json"},
                   master.folder() + "/sim-ros.log");
  ros_bridge::RosRuntime runtime("sim_ros_test");
  TopicProbe probe(runtime.node());
  runtime.start_spinning();
  ASSERT_TRUE(probe.wait_for_pose(30.0)) << sim.log();
  ASSERT_TRUE(probe.wait_for_connections(10.0)) << sim.log();

  // Holds the start pose, publishing every control tick and the full joint state.
  const Eigen::Vector3d start = probe.position();
  const Eigen::Vector4d Q = probe.orientation();
  const long count_before = probe.pose_count();
  sleep_s(1.0);
  EXPECT_GT(probe.pose_count() - count_before, 500) << "/cartesian_pose at ~1 kHz";
  EXPECT_LT((probe.position() - start).norm(), 0.002);
  ASSERT_TRUE(probe.joints().has_value());
  EXPECT_EQ(probe.joints()->position.size(), 9u);
  ASSERT_TRUE(probe.progress().has_value());
  EXPECT_EQ(nlohmann::json::parse(*probe.progress())["success"], false);

  // Malformed messages change nothing.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // (Apart in time: the subscriptions keep only the newest message.)
  probe.send_pose(start + Eigen::Vector3d(0, 0, nan), Q);
  sleep_s(0.05);
  probe.send_stiffness({2000, 2000, 2000, 30, 30});  // 5 entries, not 7
  sleep_s(0.05);
  probe.send_configuration({0, 0, 0, 0, 0, 0, static_cast<float>(nan)});
  sleep_s(0.05);
  probe.send_stiffness({-5, 600, 600, 30, 30, 30, 0});  // negative
  sleep_s(0.05);
  probe.send_hand(Eigen::Vector3d(0, 0, 1e4));  // no person pulls with 10 kN
  sleep_s(0.5);
  EXPECT_LT((probe.position() - start).norm(), 0.002) << sim.log();

  // Stiff enough to beat the 30 N detent (clipped error 5 cm × 2000 N/m = 100 N): the plug comes
  // out and the TCP reaches the attractor 6 cm up.
  const Eigen::Vector3d up = start + Eigen::Vector3d(0, 0, 0.06);
  probe.send_stiffness({2000, 2000, 2000, 30, 30, 30, 0});
  sleep_s(0.1);
  probe.send_pose(up, Q);
  sleep_s(3.0);
  EXPECT_LT((probe.position() - up).norm(), 0.005) << "at " << probe.position().transpose();
  EXPECT_EQ(nlohmann::json::parse(*probe.progress())["metrics"]["released"], 1.0);

  // Passive (zero stiffness, as the learner makes the controller for a demonstration): the hand
  // guides the arm.
  const Eigen::Vector3d before_hand = probe.position();
  probe.send_stiffness({0, 0, 0, 0, 0, 0, 0});
  sleep_s(0.3);
  for (int i = 0; i < 50; ++i) {
    probe.send_hand(Eigen::Vector3d(0, -10.0, 0));
    sleep_s(0.01);
  }
  EXPECT_LT(probe.position().y() - before_hand.y(), -0.01) << "the hand moved the arm";

  const int status = sim.stop(SIGTERM, 10.0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << sim.log();
  const nlohmann::json summary = last_json_line(sim.log());
  EXPECT_GE(summary["rejected_messages"].get<long>(), 5) << sim.log();
  EXPECT_GT(summary["ticks"].get<long>(), 3000);
  std::cout << "sim-ros summary: " << summary.dump() << "\n";
}

}  // namespace
}  // namespace ilosa::test
