// The SpaceNavigator's mapping without the device: axes as spacenav_node's /spacenav/offset
// (u = (z, −x, y) / full scale), clamping to [−1, 1], the dead-band, a silent device reading
// zero, and the two buttons as the goal label and pause (once per press, a short press between
// two reads not lost); and that opening the device without spacenavd fails with the reason.
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "transport/spacenav_device.hpp"
#include "transport/spacenav_teleop.hpp"
#include "transport/teleop_inputs.hpp"

namespace ilosa::transport {
namespace {

TEST(Spacenav, AxesAreThoseOfSpacenavNodeScaledAndClamped) {
  const SpacenavOptions options;  // full scale 512, dead-band 0.05
  EXPECT_TRUE(spacenav_offset(0, 0, 256, options).isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(spacenav_offset(256, 0, 0, options).isApprox(Eigen::Vector3d(0, -0.5, 0)));
  EXPECT_TRUE(spacenav_offset(0, 256, 0, options).isApprox(Eigen::Vector3d(0, 0, 0.5)));
  EXPECT_TRUE(spacenav_offset(-2000, 700, -512, options).isApprox(Eigen::Vector3d(-1, 1, 1)));
}

TEST(Spacenav, TheDeadBandZeroesEachSmallAxis) {
  const SpacenavOptions options;
  // 20 / 512 = 0.039 < 0.05 on x; 30 / 512 = 0.059 > 0.05 on z.
  EXPECT_TRUE(spacenav_offset(-20, 30, 20, options).isApprox(Eigen::Vector3d(0, 0, 30.0 / 512)));
  SpacenavOptions none;
  none.dead_band = 0.0;
  EXPECT_NEAR(spacenav_offset(0, 0, 1, none).x(), 1.0 / 512, 1e-12);
  SpacenavOptions bad;
  bad.dead_band = 1.5;
  EXPECT_THROW(bad.validate(), InvalidInput);
  bad = SpacenavOptions{};
  bad.full_scale = 0.0;
  EXPECT_THROW(SpacenavTeleop{bad}, InvalidInput);
}

TEST(Spacenav, ASilentDeviceReadsZero) {
  SpacenavTeleop teleop;
  EXPECT_TRUE(teleop.offset_at(10.0).isZero());
  teleop.on_motion(0, 0, 512, 10.0);
  EXPECT_TRUE(teleop.offset_at(10.2).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(teleop.offset_at(10.6).isZero()) << "older than hold_s (0.5 s)";
}

TEST(Spacenav, ButtonsLabelTheGoalAndPauseOncePerPress) {
  SpacenavTeleop teleop;
  TeleopInputs inputs;
  teleop.on_motion(0, 0, 256, 0.0);
  std::vector<session::SessionInput> in =
      inputs.take(teleop.offset_at(0.0), teleop.latest_buttons());
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].kind, session::InputKind::kTeleop);
  EXPECT_TRUE(inputs.take(teleop.offset_at(0.01), teleop.latest_buttons()).empty())
      << "an unchanged offset is not sent again";
  // A short press of button 0 between two reads: still one goal label.
  teleop.on_button(0, true, 0.02);
  teleop.on_button(0, false, 0.03);
  in = inputs.take(teleop.offset_at(0.04), teleop.latest_buttons());
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].kind, session::InputKind::kGoal);
  EXPECT_TRUE(inputs.take(teleop.offset_at(0.05), teleop.latest_buttons()).empty());
  // Button 1 held over several reads: one pause.
  teleop.on_button(1, true, 0.06);
  in = inputs.take(teleop.offset_at(0.07), teleop.latest_buttons());
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].kind, session::InputKind::kCommand);
  EXPECT_EQ(in[0].command, session::SessionCommand::kPause);
  EXPECT_TRUE(inputs.take(teleop.offset_at(0.08), teleop.latest_buttons()).empty());
  teleop.on_button(7, true, 0.09);  // a third button: not used
  EXPECT_TRUE(inputs.take(teleop.offset_at(0.1), teleop.latest_buttons()).empty());
  // The cap released: u back to zero, sent once.
  in = inputs.take(teleop.offset_at(1.0), teleop.latest_buttons());
  ASSERT_EQ(in.size(), 1u);
  EXPECT_TRUE(in[0].value.isZero());
}

TEST(Spacenav, WithoutSpacenavdOpeningFailsWithTheReason) {
  // No spacenavd runs on the test machines; where one does, the device opens instead.
  std::string why_not;
  const std::unique_ptr<SpacenavDevice> device = SpacenavDevice::open(why_not);
  if (device) GTEST_SKIP() << "spacenavd answers on this machine";
  EXPECT_NE(why_not.find("spacenavd"), std::string::npos);
}

}  // namespace
}  // namespace ilosa::transport
