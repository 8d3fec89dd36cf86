// A learner seen on a plane: the plane of least spread, bad plane text, and the sampled force
// of a straight demonstration pointing along the demonstrated motion.
#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "learners/demonstration.hpp"
#include "report/learner_plane.hpp"

namespace ilosa::report {
namespace {

TEST(LearnerPlane, PlaneOfLeastSpreadAndParsing) {
  Eigen::MatrixXd points(3, 3);
  points << 0, 0, 0.3, 1, 0.2, 0.3, 0.5, 0.5, 0.3;
  const PlaneSection plane = plane_of_least_spread(points);
  EXPECT_EQ(plane.fixed_axis, 2);
  EXPECT_DOUBLE_EQ(plane.value_m, 0.3);
  EXPECT_EQ(plane.axes[0], 0);
  EXPECT_EQ(plane.axes[1], 1);
  EXPECT_EQ(parse_plane("y=0.1", "--plane").fixed_axis, 1);
  const PlaneSection board = plane_through_median(points, 2);
  EXPECT_EQ(board.fixed_axis, 2);
  EXPECT_DOUBLE_EQ(board.value_m, 0.3);
  EXPECT_THROW(plane_through_median(points, 3), InvalidInput);
  EXPECT_THROW(parse_plane("w=1", "--plane"), InvalidInput);
  EXPECT_THROW(parse_plane("z=abc", "--plane"), InvalidInput);
}

TEST(LearnerPlane, ForceOfAStraightDemonstrationPointsAlongIt) {
  learners::Demonstration d;
  const int n = 30;
  d.time_s.resize(n);
  d.positions_m.resize(n, 3);
  d.orientations.resize(n, 4);
  d.gripper_width_m.setConstant(n, 0.04);
  for (int i = 0; i < n; ++i) {
    d.time_s(i) = 0.1 * i;
    d.positions_m.row(i) << 0.4 + 0.01 * i, 0.0, 0.3;
    d.orientations.row(i) << 1, 0, 0, 0;
  }
  learners::LearnerConfig config;
  config.optimizer = "none";
  config.attractor_kernel =
      "const(value=0.0005,bounds=[0.0005,0.04])*rbf(ard,length_scale=[0.05,0.05,0.05],"
      "bounds=[0.025,0.2])+white(noise=0.0001,bounds=[0.0001,0.0005])";
  learners::IlosaLearner learner(config);
  learner.train(learners::build_training_set({d}, 2));
  const PlaneSection plane = parse_plane("z=0.3", "plane");
  const PlaneWindow window{{0.45, 0.6}, {-0.01, 0.01}};
  PlaneSampling sampling;
  sampling.arrows = 5;
  sampling.samples = 5;
  const LearnerPlaneFields fields = sample_learner_plane(learner, plane, window, sampling);
  ASSERT_EQ(fields.force.u.rows(), 5);
  // On the demonstrated line the force pulls along +x, and much more than sideways.
  for (int j = 0; j < 5; ++j) {
    EXPECT_GT(fields.force.u(2, j), 1.0) << j;
    EXPECT_LT(std::abs(fields.force.v(2, j)), 0.2 * fields.force.u(2, j)) << j;
  }
  // The variance is lowest along the data and never above the prior.
  EXPECT_LT(fields.variance.values.minCoeff(), 0.5 * fields.prior_variance);
  EXPECT_LE(fields.variance.values.maxCoeff(), fields.prior_variance * (1 + 1e-12));
  EXPECT_EQ(fields.data.rows(), n);
  sampling.arrows = 1;
  EXPECT_THROW(sample_learner_plane(learner, plane, window, sampling), InvalidInput);
}

}  // namespace
}  // namespace ilosa::report
