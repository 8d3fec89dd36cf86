#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "temp_files.hpp"

#include "common/errors.hpp"
#include "learners/demonstration.hpp"

namespace ilosa::learners {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(DemonstrationCsv, ReadsTheReferenceDemonstration) {
  const Demonstration d =
      read_demonstration_csv(std::string(ILOSA_SOURCE_DIR) + "/data/reference-replay/demo.csv");
  EXPECT_EQ(d.time_s.size(), 80);
  EXPECT_EQ(d.joints_rad.cols(), 0);
  EXPECT_NEAR(d.positions_m(0, 0), 0.600173, 1e-12);
  EXPECT_EQ(d.orientations.row(0), Eigen::RowVector4d(0, 1, 0, 0));
  EXPECT_EQ(d.gripper_width_m(0), 0.04);
}

TEST(DemonstrationCsv, NormalisesQuaternionsAndReadsJoints) {
  const Demonstration d = read_demonstration_csv(
      write("demo_joints.csv",
            "t,x,y,z,qw,qx,qy,qz,gripper,q1,q2\n0,0.1,0.2,0.3,2,0,0,0,0.04,0.5,0.6\n"
            "0.1,0.1,0.2,0.31,0,0,0,3,0.04,0.55,0.65\n0.2,0.1,0.2,0.32,0,0,0,1,0.04,0.6,0.7\n"));
  EXPECT_EQ(d.orientations.row(0), Eigen::RowVector4d(1, 0, 0, 0));
  EXPECT_EQ(d.orientations.row(1), Eigen::RowVector4d(0, 0, 0, 1));
  ASSERT_EQ(d.joints_rad.cols(), 2);
  EXPECT_EQ(d.joints_rad(2, 1), 0.7);
  const TrainingSet set = build_training_set({d}, 1);
  EXPECT_EQ(set.nullspace_joints_rad.rows(), 3);
  EXPECT_NEAR(set.attractor_targets_m(0, 2), 0.01, 1e-15);
}

TEST(DemonstrationCsv, RejectsBadFiles) {
  EXPECT_THROW(
      read_demonstration_csv(write("d1.csv", "t,x,y,z,qw,qx,qy,gripper\n0,0,0,0,1,0,0,0\n")),
      InvalidInput);  // no qz
  try {
    read_demonstration_csv(write("d2.csv", "t,x,y,z,qw,qx,qy,qz,gripper\n0,0,0,0,0,0,0,0,0.04\n"));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("quaternion of sample 0 is zero"));
  }
  EXPECT_THROW(read_demonstration_csv(write("d3.csv",
                                            "t,x,y,z,qw,qx,qy,qz,gripper\n"
                                            "0,0,0,0,1,0,0,0,0.04\n0,0,0,0,1,0,0,0,0.04\n")),
               InvalidInput);  // time does not increase
  EXPECT_THROW(read_demonstration_csv(testing::temp_path("missing.csv")), InvalidInput);
}

}  // namespace
}  // namespace ilosa::learners
