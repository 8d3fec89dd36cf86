#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "teach/api_requests.hpp"
#include "teach/control_arbiter.hpp"

namespace ilosa::teach {
namespace {

TEST(ApiRequests, CommandsMapToSessionInputs) {
  EXPECT_EQ(parse_command_request("{\"command\": \"goal\"}").kind, session::InputKind::kGoal);
  const auto save = parse_command_request("{\"command\": \"save\", \"path\": \"m.json\"}");
  EXPECT_EQ(save.command, session::SessionCommand::kSave);
  EXPECT_EQ(save.path, "m.json");
  EXPECT_EQ(parse_command_request("{\"command\": \"undo-last-round\"}").command,
            session::SessionCommand::kUndoLastRound);
  EXPECT_THROW(parse_command_request("{\"command\": \"run\", \"path\": \"x\"}"), InvalidInput);
  EXPECT_THROW(parse_command_request("{\"command\": \"run\", \"extra\": 1}"), InvalidInput);
}

TEST(ApiRequests, InputsMapToSessionInputs) {
  const auto in = parse_input_request("{\"hand_force\": [1, 2, 3], \"teleop\": [0, -1, 0.5]}");
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[0].kind, session::InputKind::kHandForce);
  EXPECT_EQ(in[0].value, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(in[1].value, Eigen::Vector3d(0, -1, 0.5));
  EXPECT_EQ(parse_input_request("{\"gripper\": 0.04}")[0].value.x(), 0.04);
  EXPECT_THROW(parse_input_request("{}"), InvalidInput);
  EXPECT_THROW(parse_input_request("{\"gripper\": 0.5}"), InvalidInput);
}

TEST(ControlArbiter, FirstClientHoldsControlUntilSilent) {
  ControlArbiter a;
  EXPECT_EQ(a.request("tab-1", 0.0), ControlArbiter::Verdict::kAccepted);
  EXPECT_EQ(a.request("tab-2", 1.0), ControlArbiter::Verdict::kOtherHasControl);
  EXPECT_EQ(a.holder(1.0), "tab-1");
  EXPECT_EQ(a.holder(ControlArbiter::kControlTimeoutS + 0.5), "");
  EXPECT_EQ(a.request("tab-2", ControlArbiter::kControlTimeoutS + 0.5),
            ControlArbiter::Verdict::kAccepted);
}

TEST(ControlArbiter, RefusesAFloodAndRecovers) {
  ControlArbiter a;
  int refused = 0;
  for (int i = 0; i < 1000; ++i)
    if (a.request("tab", 1e-5 * i) == ControlArbiter::Verdict::kTooManyRequests) ++refused;
  EXPECT_GT(refused, 800);
  EXPECT_EQ(a.request("tab", 1.0), ControlArbiter::Verdict::kAccepted);
}

}  // namespace
}  // namespace ilosa::teach
