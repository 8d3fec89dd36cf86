// The GP dynamical system's field: the stabilising prior −α∇Σ against finite differences of Σ,
// the gain's calibration, the uncertainty modulation, and learning from a real shape.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "common/errors.hpp"
#include "gp/exact_gp.hpp"
#include "kernels/kernel_registry.hpp"
#include "lasa/dynamical_system.hpp"
#include "learners/stabilizer.hpp"

namespace {

using ilosa::lasa::FieldTerms;
using ilosa::lasa::GpDynamicalSystem;

// A small fixed-θ system: an arc of 12 positions (m) with velocities along it.
GpDynamicalSystem arc_system() {
  Eigen::MatrixXd X(12, 2), Y(12, 2);
  for (int i = 0; i < 12; ++i) {
    const double s = 0.25 * i;
    X.row(i) << 0.04 * std::cos(s), 0.03 * std::sin(s);
    Y.row(i) << 0.04 * std::sin(s), -0.03 * std::cos(s);
  }
  auto kernel = ilosa::kernels::make_kernel(
      "const(value=4e-4)*matern32(ard,length_scale=[0.012,0.008])+white(noise=1e-6,bounds=[1e-9,1]"
      ")");
  kernel->bind_input_dimension(2);
  auto gp = std::make_unique<ilosa::gp::ExactGp>();
  gp->fit(*kernel, X, Y);
  return GpDynamicalSystem(std::move(gp));
}

TEST(LasaDynamicalSystem, StabilizingPriorIsMinusAlphaTimesTheVarianceGradient) {
  auto system = arc_system();
  system.calibrate_stabilizer("variance-gradient", 0.01);
  const double alpha = system.stabilizer_gain();
  ASSERT_GT(alpha, 0);
  // Central differences of Σ with h = 1e-7 m (the length scales are ~1e-2 m; Matérn 3/2 is C¹,
  // and no test point sits on a training input where its second derivative jumps). Tolerance:
  // 1e-6 relative to the gradient's norm (the truncation error is O(h²/ℓ²) ≈ 1e-10, round-off
  // ≈ ε Σ / h ≈ 1e-9 of Σ/ℓ).
  const double h = 1e-7;
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.045, 0.01), Eigen::Vector2d(0.0, 0.0),
                                   Eigen::Vector2d(-0.02, 0.05), Eigen::Vector2d(0.03, 0.021)}) {
    Eigen::Vector2d fd;
    for (int d = 0; d < 2; ++d) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e(d) = h;
      fd(d) = -alpha * (system.variance(x + e) - system.variance(x - e)) / (2 * h);
    }
    const Eigen::Vector2d analytic = system.stabilizing_velocity(x);
    EXPECT_LE((analytic - fd).norm(), 1e-6 * analytic.norm()) << x.transpose();
    // The prior points down the variance: towards the data.
    EXPECT_LT(system.variance(x + 1e-4 * analytic / analytic.norm()), system.variance(x));
  }
}

TEST(LasaDynamicalSystem, GainCapsThePriorsSpeedAtTheShiftedSamples) {
  auto system = arc_system();
  system.calibrate_stabilizer("variance-gradient", 0.01);
  const Eigen::MatrixXd X = system.regressor().inputs();
  const Eigen::Vector2d shift(0.012, 0.008);
  double largest = 0;
  for (Eigen::Index j = 0; j < X.rows(); ++j)
    largest = std::max(largest, system.stabilizing_velocity(X.row(j).transpose() + shift).norm());
  EXPECT_NEAR(largest, 0.01, 1e-12);
}

// A stabiliser added to the registry from outside is the field's prior like the library's: the
// system makes it by name, calibrates it with the speed limit, and adds its pull.
class ConstantPull final : public ilosa::learners::Stabilizer {
 public:
  std::string name() const override { return "test-constant-pull"; }
  void calibrate(const ilosa::gp::Regressor&, double max_magnitude) override {
    gain_ = max_magnitude;
  }
  void add_pull(const ilosa::gp::PointPrediction&, Eigen::Ref<Eigen::VectorXd> v) const override {
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) += gain_ * static_cast<double>(i + 1);
  }
  double gain() const override { return gain_; }
  void set_gain(double gain) override { gain_ = gain; }

 private:
  double gain_ = 0;
};

TEST(LasaDynamicalSystem, TheStabilizerComesFromTheRegistryByName) {
  ilosa::learners::stabilizer_registry().add("test-constant-pull", "a constant pull, for this test",
                                             [] { return std::make_unique<ConstantPull>(); });
  auto system = arc_system();
  EXPECT_EQ(system.stabilizer_gain(), 0);
  EXPECT_THROW(system.calibrate_stabilizer("variance-gradients", 0.01), ilosa::InvalidInput);
  EXPECT_THROW(system.calibrate_stabilizer("test-constant-pull", 0), ilosa::InvalidInput);
  system.calibrate_stabilizer("test-constant-pull", 0.01);
  EXPECT_EQ(system.stabilizer_gain(), 0.01);
  const Eigen::Vector2d x(0.01, 0.02);
  const Eigen::Vector2d with = system.velocity(x, {true, false, 0.5});
  const Eigen::Vector2d without = system.velocity(x, {false, false, 0.5});
  EXPECT_NEAR((with - without - Eigen::Vector2d(0.01, 0.02)).norm(), 0, 1e-15);
  EXPECT_EQ(system.stabilizing_velocity(x), Eigen::Vector2d(0.01, 0.02));
}

TEST(LasaDynamicalSystem, ModulationFadesTheLearnedVelocityAwayFromTheData) {
  auto system = arc_system();
  system.calibrate_stabilizer("variance-gradient", 0.01);
  const FieldTerms plain{false, false, 0.5}, modulated{false, true, 0.5};
  // On the data Σ ≪ Σ_max: unchanged.
  const Eigen::Vector2d on(0.04, 0.0);
  EXPECT_EQ(system.velocity(on, plain), system.velocity(on, modulated));
  // Far away Σ → Σ_max: the learned velocity vanishes, the prior alone remains.
  const Eigen::Vector2d far(0.3, -0.3);
  EXPECT_LT(system.velocity(far, modulated).norm(), 1e-6 * 0.04);
  const FieldTerms both{true, true, 0.5};
  EXPECT_EQ(system.velocity(far, both),
            system.velocity(far, modulated) + system.stabilizing_velocity(far));
}

TEST(LasaDynamicalSystem, LearnsAShapesVelocities) {
  const auto shape =
      ilosa::lasa::load_shape(std::string(ILOSA_SOURCE_DIR) + "/data/lasa/Sine.csv", 1e-3);
  ilosa::lasa::LasaConfig config;
  config.every = 40;
  // A start near the optimum's scale (the default start, all 1, needs the 20 restarts of the
  // recipe to escape the everything-is-noise optimum).
  config.kernel = "const(value=1e-3)*matern32(ard,length_scale=0.01)+white(noise=1e-5)";
  config.restarts = 1;
  config.threads = 1;
  const auto set = ilosa::lasa::subsample(shape, config.first_sample, config.every);
  auto learned = ilosa::lasa::learn_dynamical_system(set, config);
  EXPECT_TRUE(learned.training.usable());
  EXPECT_GT(learned.fit_seconds, 0);
  // The posterior mean at the training inputs explains most of the velocities: its error is
  // below a quarter of their RMS (zero would give all of it). It cannot go much lower: the
  // demonstrations differ by a few mm/s where they cross, which the LML assigns to the noise.
  const FieldTerms plain;
  double error = 0;
  for (Eigen::Index i = 0; i < set.X.rows(); ++i)
    error += (learned.system.velocity(set.X.row(i).transpose(), plain) - set.Y.row(i).transpose())
                 .squaredNorm();
  const double rms = std::sqrt(error / static_cast<double>(set.X.rows()));
  EXPECT_LT(rms, 0.25 * std::sqrt(set.Y.squaredNorm() / static_cast<double>(set.X.rows())));
}

}  // namespace
