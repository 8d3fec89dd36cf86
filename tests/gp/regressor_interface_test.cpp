// The regressor conformance suite: every registered regressor (the names come from the
// registry) against the definitions of the interface the learner uses: observation_noise(),
// add_rank_one_to_targets (Y += w εᵀ), add_to_target_row, mean_weights (μ(x) = c(x)ᵀY, and c
// itself against its closed form), the single-point path against the batch one, ∇Σ against
// central differences, clone(), and the capabilities (inducing inputs, point weights).
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "common/errors.hpp"
#include "gp/exact_lml.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/sparse_inducing.hpp"
#include "kernels/kernel_registry.hpp"
#include "sparse_test_data.hpp"

namespace ilosa::gp {
namespace {

using testdata::Data;
using testdata::expect_same;
using testdata::helix;

// The kernels a regressor is tried with, in order: the first one it accepts is used (the compact
// GP needs a compactly supported one).
const std::vector<std::string> kKernels = {
    "const(value=0.5)*rbf(ard,length_scale=0.15)+white(noise=0.01)",
    "const(value=0.5)*wendland(ard,length_scale=0.25)+white(noise=0.01)"};

struct Case {
  std::string regressor;
  std::string kernel;
};

Case case_of(const std::string& regressor) {
  const Data d = helix(12, 20);
  for (const auto& spec : kKernels) {
    auto kernel = kernels::make_kernel(spec);
    try {
      make_regressor(regressor)->fit(*kernel, d.X, d.Y);
      return {regressor, spec};
    } catch (const InvalidInput&) {
    }
  }
  ADD_FAILURE() << regressor << " accepts none of the suite's kernels";
  return {regressor, kKernels.front()};
}

std::vector<Case> all_registered() {
  std::vector<Case> cases;
  for (const auto& name : regressor_names()) cases.push_back(case_of(name));
  return cases;
}

class RegressorInterface : public ::testing::TestWithParam<Case> {
 protected:
  // Fixed inducing inputs (every 4th sample) so that a refit uses the same Z.
  std::unique_ptr<Regressor> make(const Data& d) const {
    RegressorOptions options;
    options.sparse.inducing_inputs =
        gather_rows(d.X, select_inducing_indices("subsample", *kernel(), d.X, d.X.rows() / 4));
    options.sparse.chunk_rows = 13;
    return make_regressor(GetParam().regressor, options);
  }
  std::unique_ptr<kernels::Kernel> kernel() const {
    auto k = kernels::make_kernel(GetParam().kernel);
    k->bind_input_dimension(3);
    return k;
  }
};

TEST_P(RegressorInterface, RankOneAndRowTargetChangesEqualARefit) {
  const Data d = helix(48, 21);
  const auto k = kernel();
  auto changed = make(d);
  changed->fit(*k, d.X, d.Y);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(48, -1, 1).array().sin();
  const Eigen::Vector2d e(0.02, -0.01);
  changed->add_rank_one_to_targets(w, e);
  const Eigen::Vector2d dy(0.3, 0.1);
  changed->add_to_target_row(17, dy);
  Eigen::MatrixXd Y = d.Y + w * e.transpose();
  Y.row(17) += dy.transpose();
  auto refit = make(d);
  refit->fit(*k, d.X, Y);
  expect_same(*changed, *refit, 1e-9);
  EXPECT_TRUE(ilosa::testing::MatricesNear(changed->targets(), Y, 1e-15));
  EXPECT_THROW(changed->add_rank_one_to_targets(w.head(3), e), InvalidInput);
  EXPECT_THROW(changed->add_to_target_row(48, dy), InvalidInput);
}

TEST_P(RegressorInterface, MeanWeightsReproduceTheMean) {
  const Data d = helix(48, 22);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  auto p = gp->make_point_prediction();
  Eigen::VectorXd c(48);
  for (const Eigen::Vector3d& x :
       {Eigen::Vector3d(0.6, 0.1, 0.35), Eigen::Vector3d(0.4, -0.1, 0.4)}) {
    gp->predict_point(x, p);
    gp->mean_weights(x, c);
    EXPECT_TRUE(
        ilosa::testing::MatricesNear(c.transpose() * d.Y, p.mean.transpose(), 1e-12, 1e-10));
  }
}

TEST_P(RegressorInterface, ObservationNoiseIsTheKernelsWhiteNoise) {
  const Data d = helix(30, 23);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  // The exact and compact GPs add their jitter (1e-10 here) to the training diagonal.
  EXPECT_NEAR(gp->observation_noise(), k->noise_variance(), 2e-10);
  auto p = gp->make_point_prediction();
  gp->predict_point(Eigen::Vector3d(0.6, 0.1, 0.35), p);
  EXPECT_NEAR(p.noisy_variance - p.latent_variance, gp->observation_noise(), 1e-15);
}

TEST_P(RegressorInterface, PointAndBatchPredictionsAgreeAndTheGradientIsTheDerivative) {
  const Data d = helix(40, 24);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  const Eigen::MatrixXd X_star = d.X.topRows(5).array() + 0.01;
  BatchPrediction batch;
  gp->predict(X_star, batch, true);
  auto p = gp->make_point_prediction();
  constexpr double h = 1e-6;
  for (Eigen::Index i = 0; i < X_star.rows(); ++i) {
    const Eigen::VectorXd x = X_star.row(i).transpose();
    gp->predict_point(x, p);
    EXPECT_TRUE(ilosa::testing::MatricesNear(p.mean, batch.mean.row(i).transpose(), 1e-12, 1e-9));
    EXPECT_NEAR(p.latent_variance, batch.latent_variance(i), 1e-12);
    EXPECT_NEAR(p.noisy_variance, batch.noisy_variance(i), 1e-12);
    EXPECT_TRUE(ilosa::testing::MatricesNear(
        p.variance_gradient, batch.variance_gradient.row(i).transpose(), 1e-10, 1e-8));
    const Eigen::VectorXd gradient = p.variance_gradient;
    for (Eigen::Index dim = 0; dim < x.size(); ++dim) {
      Eigen::VectorXd plus = x, minus = x;
      plus(dim) += h;
      minus(dim) -= h;
      gp->predict_point(plus, p);
      const double v_plus = p.latent_variance;
      gp->predict_point(minus, p);
      EXPECT_NEAR(gradient(dim), (v_plus - p.latent_variance) / (2 * h), 1e-6)
          << "dimension " << dim;
    }
  }
}

TEST_P(RegressorInterface, CloneAndCapabilitiesKeepTheirPromises) {
  const Data d = helix(40, 25);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  EXPECT_EQ(gp->name(), GetParam().regressor);
  const auto copy = gp->clone();
  const Eigen::Vector3d x(0.5, 0.05, 0.3);
  auto p = gp->make_point_prediction(), q = copy->make_point_prediction();
  gp->predict_point(x, p);
  copy->predict_point(x, q);
  EXPECT_EQ(p.mean, q.mean);
  EXPECT_EQ(p.noisy_variance, q.noisy_variance);
  const Eigen::MatrixXd Z = gp->inducing_inputs();
  if (Z.size() > 0) {
    EXPECT_EQ(Z.cols(), d.X.cols());
    EXPECT_LE(Z.rows(), gp->size());
  }
  if (!gp->has_point_weights()) return;
  // The point weights are c(x) of the last step, and the solved rank-one change is the plain one.
  Eigen::VectorXd c(gp->size());
  gp->mean_weights(x, c);
  gp->predict_point(x, p);
  const Eigen::VectorXd weights = gp->last_point_weights();
  EXPECT_TRUE(ilosa::testing::MatricesNear(weights, c, 1e-12, 1e-10));
  const Eigen::Vector2d e(0.02, -0.01);
  const Eigen::VectorXd w = 3.0 * gp->last_point_weights();  // any w with a known solve
  Eigen::MatrixXd K;
  k->gram(d.X, K);
  K.diagonal().array() += gp->observation_noise() - k->noise_variance();
  const Eigen::VectorXd K_inverse_w = K.ldlt().solve(w);
  auto plain = gp->clone();
  gp->add_solved_rank_one_to_targets(w, K_inverse_w, e);
  plain->add_rank_one_to_targets(w, e);
  expect_same(*gp, *plain, 1e-9);
}

// The capabilities training asks for by name are the instance's, and true: a regressor that
// uses inducing inputs has them after fit(), one that claims the exact GP's dense likelihood
// has it (training then evaluates the fused objective in its place).
TEST_P(RegressorInterface, CapabilitiesByNameAreTheInstancesAndHold) {
  const Data d = helix(40, 27);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  const RegressorCapabilities by_name = regressor_capabilities(GetParam().regressor);
  EXPECT_EQ(by_name.uses_inducing_inputs, gp->uses_inducing_inputs());
  EXPECT_EQ(by_name.has_dense_exact_likelihood, gp->has_dense_exact_likelihood());
  EXPECT_EQ(gp->uses_inducing_inputs(), gp->inducing_inputs().size() > 0);
  if (gp->has_dense_exact_likelihood()) {
    const double dense = exact_log_marginal_likelihood(*k, d.X, d.Y, JitterOptions{}, nullptr);
    EXPECT_NEAR(gp->log_marginal_likelihood(), dense, 1e-9 * std::abs(dense));
  }
}

// A clone owns everything it conditions on (kernel, factors, data): changing, refitting or
// destroying the original leaves it predicting as before. A copy sharing the kernel or the
// factorisation with its original fails here (or under ASan, reading freed memory).
TEST_P(RegressorInterface, ACloneIsDeepAndIndependentOfItsOriginal) {
  const Data d = helix(40, 26);
  const auto k = kernel();
  auto gp = make(d);
  gp->fit(*k, d.X, d.Y);
  const auto copy = gp->clone();
  EXPECT_NE(&copy->kernel(), &gp->kernel());
  const Eigen::Vector3d x(0.45, 0.02, 0.33);
  auto before = copy->make_point_prediction(), after = copy->make_point_prediction();
  copy->predict_point(x, before);
  const Eigen::VectorXd theta = copy->kernel().log_hyperparameters();

  gp->add_to_targets(Eigen::MatrixXd::Constant(d.Y.rows(), d.Y.cols(), 0.25));
  gp->append(Eigen::Vector3d(0.5, 0.0, 0.3), Eigen::Vector2d(1.0, -1.0));
  auto other = k->clone();
  other->set_log_hyperparameters(other->log_hyperparameters().array() + 0.1);
  gp->fit(*other, d.X, d.Y);
  gp.reset();

  copy->predict_point(x, after);
  EXPECT_EQ(after.mean, before.mean);
  EXPECT_EQ(after.noisy_variance, before.noisy_variance);
  EXPECT_EQ(after.variance_gradient, before.variance_gradient);
  EXPECT_EQ(copy->kernel().log_hyperparameters(), theta);
  EXPECT_EQ(copy->size(), d.X.rows());
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, RegressorInterface, ::testing::ValuesIn(all_registered()),
                         [](const auto& info) {
                           std::string name = info.param.regressor;
                           for (auto& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// The closed forms: exact c = (K + σ²I)⁻¹ k*, sparse-vfe c = K_fu Σ⁻¹ k_u / σ² with
// Σ = K_uu + K_uf K_fu/σ², sparse-fitc c = Λ⁻¹ K_fu Σ⁻¹ k_u with Σ = K_uu + K_uf Λ⁻¹ K_fu.
TEST(MeanWeights, EqualTheirClosedForms) {
  const Data d = helix(40, 24);
  const auto k =
      kernels::make_kernel("const(value=0.5)*rbf(ard,length_scale=0.15)+white(noise=0.01)");
  k->bind_input_dimension(3);
  const Eigen::Vector3d x(0.55, 0.05, 0.33);
  const Eigen::MatrixXd Z = d.X(Eigen::seq(0, 39, 3), Eigen::all);
  RegressorOptions options;
  options.sparse.inducing_inputs = Z;
  const double s2 = 0.01;
  Eigen::MatrixXd K, Kfu, Kuu, ks, ku;
  k->gram(d.X, K);
  k->cross(d.X, Z, Kfu);
  k->cross(Z, Z, Kuu);
  k->cross(d.X, x.transpose(), ks);
  k->cross(Z, x.transpose(), ku);
  Eigen::VectorXd c(40);
  auto exact = make_regressor("exact", options);
  exact->fit(*k, d.X, d.Y);
  exact->mean_weights(x, c);
  K.diagonal().array() += 1e-10;
  EXPECT_TRUE(ilosa::testing::MatricesNear(c, K.ldlt().solve(ks), 1e-8, 1e-8));
  auto vfe = make_regressor("sparse-vfe", options);
  vfe->fit(*k, d.X, d.Y);
  vfe->mean_weights(x, c);
  Eigen::MatrixXd Sigma = Kuu + Kfu.transpose() * Kfu / s2;
  EXPECT_TRUE(ilosa::testing::MatricesNear(c, Kfu * Sigma.ldlt().solve(ku) / s2, 1e-7, 1e-7));
  auto fitc = make_regressor("sparse-fitc", options);
  fitc->fit(*k, d.X, d.Y);
  fitc->mean_weights(x, c);
  const Eigen::VectorXd q = (Kfu * Kuu.ldlt().solve(Kfu.transpose())).diagonal();
  const Eigen::VectorXd lambda = (K.diagonal().array() - 1e-10 - q.array()).matrix();
  Sigma = Kuu + Kfu.transpose() * lambda.cwiseInverse().asDiagonal() * Kfu;
  EXPECT_TRUE(ilosa::testing::MatricesNear(
      c, lambda.cwiseInverse().asDiagonal() * (Kfu * Sigma.ldlt().solve(ku)), 1e-7, 1e-7));
}

}  // namespace
}  // namespace ilosa::gp
