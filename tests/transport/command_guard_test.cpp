#include <limits>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "transport/command_guard.hpp"

namespace ilosa::transport {
namespace {

TEST(CommandGuard, StateAgeDecidesWhetherThePolicyMayRun) {
  GuardOptions options;
  options.stale_timeout_s = 0.1;
  const CommandGuard guard(options);
  EXPECT_EQ(guard.check_state(std::nullopt, 5.0), StateHealth::kNone);
  RobotSample sample;
  sample.received_s = 5.0;
  EXPECT_EQ(guard.check_state(sample, 5.05), StateHealth::kFresh);
  EXPECT_EQ(guard.check_state(sample, 5.2), StateHealth::kStale);
}

TEST(CommandGuard, InvalidCommandsRepeatTheLastSafeOne) {
  CommandGuard guard;
  std::string rejected;
  control::ImpedanceCommand bad;
  bad.p_WD.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(guard.filter(bad, rejected).has_value()) << "nothing safe yet: send nothing";
  EXPECT_FALSE(rejected.empty());

  control::ImpedanceCommand good;
  good.p_WD = Eigen::Vector3d(0.4, 0.1, 0.3);
  ASSERT_TRUE(guard.filter(good, rejected).has_value());
  EXPECT_TRUE(rejected.empty());

  control::ImpedanceCommand too_stiff = good;
  too_stiff.p_WD.x() = 0.5;
  too_stiff.stiffness[0] = 1e6;
  const std::optional<control::ImpedanceCommand> sent = guard.filter(too_stiff, rejected);
  ASSERT_TRUE(sent.has_value());
  EXPECT_EQ(sent->p_WD, good.p_WD) << "the last safe command, not the refused one";
  EXPECT_NE(rejected.find("stiffness"), std::string::npos) << rejected;
  ASSERT_TRUE(guard.filter(bad, rejected).has_value());
  EXPECT_TRUE(guard.filter(bad, rejected)->p_WD.allFinite());
}

TEST(CommandGuard, PassiveAndHoldSitAtTheMeasuredPose) {
  control::RobotState state;
  state.p_WE_m = Eigen::Vector3d(0.3, 0.2, 0.1);
  state.q_rad.setConstant(0.5);
  const control::ImpedanceCommand passive = passive_command(state);
  EXPECT_EQ(passive.p_WD, state.p_WE_m);
  EXPECT_TRUE(passive.stiffness.isZero());
  EXPECT_EQ(passive.k_ns_nm_per_rad, 0.0);
  const control::ImpedanceCommand hold = hold_command(state);
  EXPECT_EQ(hold.q_ns_rad, state.q_rad);
  EXPECT_GT(hold.stiffness.minCoeff(), 0.0);
  EXPECT_NO_THROW(control::validate(hold));
}

TEST(CommandGuard, OptionsAreValidated) {
  GuardOptions options;
  options.stale_timeout_s = 0.0;
  EXPECT_THROW(CommandGuard{options}, InvalidInput);
}

}  // namespace
}  // namespace ilosa::transport
