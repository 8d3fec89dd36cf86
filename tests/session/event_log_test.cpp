#include <string>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "session/event_log.hpp"

namespace ilosa::session {
namespace {

std::string parse_error(const std::string& csv) {
  try {
    EventLog::parse(csv, "events.csv");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(EventLog, RoundTripsEveryEventBitForBit) {
  EventLog log;
  log.add_input(0, 0.0, SessionInput::make_command(SessionCommand::kDemonstrate));
  log.add_input(3, 0.03, SessionInput::hand_force({0.1, -1.0 / 3.0, 15.000000000000002}));
  log.add_input(7, 0.07, SessionInput::teleop({1e-17, -0.7, 1}));
  log.add_input(7, 0.07, SessionInput::gripper(0.0123456789012345));
  log.add_input(9, 0.09, SessionInput::goal());
  log.add_input(9, 0.09, SessionInput::make_command(SessionCommand::kSave, "a, \"b\".json"));
  control::RobotState s;
  s.time_s = 0.1 + 1e-16;
  s.q_rad << 0.1, -0.2, 0.3, -2.0, 0.5, 1.6, 0.7;
  s.p_WE_m = {0.3071, 1.0 / 7.0, 0.48};
  s.Q_WE = Eigen::Quaterniond(0.01, 0.99, 0.05, -0.02).normalized();
  s.gripper_width_m = 0.08;
  log.add_state(10, s);
  log.add_end(11, 0.11);

  const EventLog back = EventLog::parse(log.to_csv(), "test");
  ASSERT_EQ(back.records().size(), log.records().size());
  EXPECT_EQ(back.to_csv(), log.to_csv());
  const auto& r = back.records();
  EXPECT_EQ(r[1].input.value.y(), -1.0 / 3.0);
  EXPECT_EQ(r[1].input.value.z(), 15.000000000000002);
  EXPECT_EQ(r[3].input.value.x(), 0.0123456789012345);
  EXPECT_EQ(r[5].input.path, "a, \"b\".json");
  EXPECT_EQ(r[6].state.p_WE_m.y(), 1.0 / 7.0);
  EXPECT_EQ(r[6].state.Q_WE.coeffs(), s.Q_WE.coeffs());
  EXPECT_EQ(r[6].state.q_rad, s.q_rad);
  EXPECT_EQ(r[6].state.time_s, s.time_s);
  EXPECT_TRUE(back.ended());
}

TEST(EventLog, MalformedLinesNameTheLineAndWhatIsWrong) {
  const std::string header = "tick,time_s,event,command,values,path\n";
  EXPECT_NE(parse_error("tick,t\n").find("header"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,teleop,,0 2 0,\n").find("line 2"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,teleop,,0 2 0,\n").find("teleop"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,teleop,,0 x 0,\n").find("'x'"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,teleop,,0 0,\n").find("expected 3"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,fly,,,\n").find("'fly'"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,command,jump,,\n").find("'jump'"), std::string::npos);
  EXPECT_NE(parse_error(header + "5,0,goal,,,\n3,0,goal,,,\n").find("before"), std::string::npos);
  EXPECT_NE(parse_error(header + "-1,0,goal,,,\n").find("tick"), std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,goal,,\n").find("6 fields"), std::string::npos);
  EXPECT_NE(parse_error(header + "1,0,end,,,\n2,0,goal,,,\n").find("after the end"),
            std::string::npos);
  EXPECT_NE(parse_error(header + "0,0,command,save,,\"a\n").find("quote"), std::string::npos);
  EXPECT_EQ(parse_error(header + "0,0,command,save,,\"a,b\"\n"), "");
}

}  // namespace
}  // namespace ilosa::session
