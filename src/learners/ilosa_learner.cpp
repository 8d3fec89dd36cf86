#include "learners/ilosa_learner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "gp/regressor_registry.hpp"
#include "gp/row_storage.hpp"
#include "kernels/kernel_registry.hpp"
#include "learners/orientation.hpp"

namespace ilosa::learners {
namespace {

constexpr Eigen::Index kOutputs = 6;  // Δx (3), then ΔK (3)

// Every regressor's options from the config; sparse ones take `inducing_inputs` if given.
gp::RegressorOptions regressor_options(const LearnerConfig& config,
                                       const Eigen::MatrixXd& inducing_inputs = {}) {
  gp::RegressorOptions options;
  options.exact.jitter.initial_jitter = config.gp_jitter;
  options.sparse.inducing = config.inducing;
  options.sparse.selection = config.inducing_selection;
  options.sparse.jitter.initial_jitter = config.gp_jitter;
  options.sparse.inducing_inputs = inducing_inputs;
  options.compact.jitter = config.gp_jitter;
  return options;
}

std::unique_ptr<gp::Regressor> make_gp(const LearnerConfig& config,
                                       const Eigen::MatrixXd& inducing_inputs = {}) {
  return gp::make_regressor(config.regressor, regressor_options(config, inducing_inputs));
}

const LearnerConfig& validated(const LearnerConfig& config) {
  config.validate();
  return config;
}

HyperparameterTrainingOptions training_options(const LearnerConfig& config) {
  HyperparameterTrainingOptions options;
  options.optimizer = config.optimizer;
  options.restarts = config.optimizer_restarts;
  options.seed = config.optimizer_seed;
  options.jitter = config.gp_jitter;
  options.regressor = config.regressor;
  options.regressor_options = regressor_options(config);
  return options;
}

}  // namespace

IlosaLearner::IlosaLearner(LearnerConfig config)
    : config_(validated(config)),
      force_split_(force_split_from_string(config_.force_split)),
      rule_(make_update_rule(config_.update_rule, {config_.clip_pseudo_inverse})),
      stabilizer_(make_stabilizer(config_.stabilizer)),
      policy_gp_(make_gp(config_)) {}

IlosaLearner::IlosaLearner(LearnerConfig config, const LearnerState& state)
    : IlosaLearner(std::move(config)) {
  state.validate();
  n_ = state.positions_m.rows();
  positions_ = state.positions_m;
  Y_.resize(n_, kOutputs);
  Y_ << state.attractor_targets_m, state.stiffness_targets;
  orientations_ = state.orientations;
  gripper_ = state.gripper_width_m;
  fit_policy(*kernels::make_kernel(state.attractor_kernel_spec), state.inducing_inputs_m);
  if (!state.nullspace_kernel_spec.empty()) {
    nullspace_positions_ = state.nullspace_positions_m;
    nullspace_joints_ = state.nullspace_joints_rad;
    fit_nullspace(*kernels::make_kernel(state.nullspace_kernel_spec),
                  state.nullspace_inducing_inputs_m);
  }
  stabilizer_->set_gain(state.stabilizer_gain);
  counters_ = state.counters;
}

void IlosaLearner::set_stabilizer(const std::string& name) {
  if (name == config_.stabilizer) return;
  auto stabilizer = make_stabilizer(name);
  if (trained()) stabilizer->calibrate(*policy_gp_, config_.max_stabilizing_force_n);
  stabilizer_ = std::move(stabilizer);
  config_.stabilizer = name;
}

HyperparameterTrainingSummary IlosaLearner::train(const TrainingSet& data) {
  const Eigen::Index n = data.positions_m.rows();
  require(n > 0 && data.positions_m.cols() == 3, "train: positions must be N x 3 with N > 0, got ",
          n, " x ", data.positions_m.cols());
  require(data.attractor_targets_m.rows() == n && data.attractor_targets_m.cols() == 3 &&
              data.stiffness_targets.rows() == n && data.stiffness_targets.cols() == 3 &&
              data.orientations.rows() == n && data.orientations.cols() == 4 &&
              data.gripper_width_m.size() == n,
          "train: the targets, orientations and gripper widths must have one row per position (", n,
          ")");
  auto kernel = kernels::make_kernel(config_.attractor_kernel);
  kernel->bind_input_dimension(3);
  const auto summary = train_hyperparameters(*kernel, data.positions_m, data.attractor_targets_m,
                                             training_options(config_));
  n_ = n;
  positions_ = data.positions_m;
  Y_.resize(n, kOutputs);
  Y_ << data.attractor_targets_m, data.stiffness_targets;  // kept as demonstrated, not clipped
  orientations_ = data.orientations;
  gripper_ = data.gripper_width_m;
  fit_policy(*kernel, summary.inducing_inputs);
  stabilizer_->calibrate(*policy_gp_, config_.max_stabilizing_force_n);
  nullspace_gp_.reset();
  if (data.nullspace_positions_m.rows() > 0) {
    nullspace_positions_ = data.nullspace_positions_m;
    nullspace_joints_ = data.nullspace_joints_rad;
    auto nullspace_kernel = kernels::make_kernel(config_.nullspace_kernel);
    nullspace_kernel->bind_input_dimension(3);
    const auto nullspace_summary = train_hyperparameters(
        *nullspace_kernel, nullspace_positions_, nullspace_joints_, training_options(config_));
    fit_nullspace(*nullspace_kernel, nullspace_summary.inducing_inputs);
  }
  counters_ = {};
  return summary;
}

void IlosaLearner::fit_policy(const kernels::Kernel& kernel,
                              const Eigen::MatrixXd& inducing_inputs) {
  policy_gp_ = make_gp(config_, inducing_inputs);
  policy_gp_->fit(kernel, positions_.topRows(n_), Y_.topRows(n_));
  point_weights_ = policy_gp_->has_point_weights();
  kernel_ = policy_gp_->kernel().clone();
  prediction_ = policy_gp_->make_point_prediction();
  resize_workspaces(std::max(positions_.rows(), n_));
  extra_row_.resize(kOutputs);
  new_target_.resize(kOutputs);
  have_prediction_ = false;
}

void IlosaLearner::resize_workspaces(Eigen::Index capacity) {
  k_star_.resize(capacity);
  solved_w_.resize(capacity);
  w_.resize(capacity);
  if (!point_weights_)
    mean_weights_.setConstant(capacity, std::numeric_limits<double>::quiet_NaN());
  dY_.resize(capacity, kOutputs);
  unclipped_.resize(capacity, kOutputs);
  clipped_rows_.reserve(static_cast<std::size_t>(capacity));
}

void IlosaLearner::fit_nullspace(const kernels::Kernel& kernel,
                                 const Eigen::MatrixXd& inducing_inputs) {
  nullspace_gp_ = make_gp(config_, inducing_inputs);
  nullspace_gp_->fit(kernel, nullspace_positions_, nullspace_joints_);
  nullspace_prediction_ = nullspace_gp_->make_point_prediction();
}

Command IlosaLearner::make_command() const {
  require(trained(), "make_command: the learner is not trained");
  Command command;
  command.nullspace_configuration_rad.setZero(nullspace_gp_ ? nullspace_joints_.cols() : 0);
  return command;
}

void IlosaLearner::predict_at(const Eigen::Vector3d& x) {
  policy_gp_->predict_point(x, prediction_);
  auto k = k_star_.head(n_);
  kernel_->cross_point(x, positions_.topRows(n_), k, nullptr);
  k.maxCoeff(&nearest_);
  const double limit = config_.attractor_distance_limit_m;
  predicted_distance_ = prediction_.mean.head<3>().cwiseMax(-limit).cwiseMin(limit);
  predicted_increment_ = prediction_.mean.tail<3>()
                             .cwiseMax(config_.min_stiffness_increment_n_per_m)
                             .cwiseMin(config_.max_stiffness_increment_n_per_m);
  unshaped_stiffness_ = (predicted_increment_.array() + config_.mean_stiffness_n_per_m)
                            .cwiseMax(config_.min_stiffness_n_per_m)
                            .cwiseMin(config_.max_stiffness_n_per_m)
                            .matrix();
  last_x_ = x;
  have_prediction_ = true;
}

void IlosaLearner::command(const Eigen::Vector3d& x, const Eigen::Vector4d& current_orientation,
                           Command& out) {
  ILOSA_DEMAND(trained());
  predict_at(x);
  const double prior = policy_gp_->kernel().prior_variance() + policy_gp_->observation_noise();
  out.variance = prediction_.noisy_variance;
  out.prior_variance = prior;
  out.predicted_attractor_distance_m = predicted_distance_;
  out.predicted_stiffness_increment_n_per_m = predicted_increment_;
  out.unshaped_stiffness_n_per_m = unshaped_stiffness_;
  out.most_correlated_sample = nearest_;
  out.stabilizing_force_n = stabilizer_->force(prediction_);
  out.attractor_distance_m = predicted_distance_;
  out.stiffness_n_per_m = unshaped_stiffness_;
  split_force(force_split_, out.stabilizing_force_n, config_.attractor_distance_limit_m,
              out.attractor_distance_m, out.stiffness_n_per_m);
  const double factor =
      uncertainty_stiffness_factor(out.variance, prior, config_.stiffness_modulation_threshold);
  out.stiffness_n_per_m *= factor;
  out.rotational_stiffness_nm_per_rad = config_.rotational_stiffness_nm_per_rad * factor;
  out.attractor_position_m = x + out.attractor_distance_m;
  const Eigen::Vector4d goal = orientations_.row(nearest_).transpose();
  out.orientation =
      saturated_slerp(current_orientation, goal, config_.max_orientation_step_fraction * kPi / 2);
  out.gripper_width_m = gripper_(nearest_);
  if (nullspace_gp_) {
    // As the public code: the null-space reference is taken at the commanded attractor.
    nullspace_gp_->predict_point(out.attractor_position_m, nullspace_prediction_);
    out.nullspace_configuration_rad = nullspace_prediction_.mean;
    const double nullspace_prior =
        nullspace_gp_->kernel().prior_variance() + nullspace_gp_->observation_noise();
    out.nullspace_stiffness_nm_per_rad =
        config_.nullspace_stiffness_nm_per_rad *
        uncertainty_stiffness_factor(nullspace_prediction_.noisy_variance, nullspace_prior,
                                     config_.nullspace_modulation_threshold);
  } else {
    out.nullspace_stiffness_nm_per_rad = 0;
  }
}

CorrectionResult IlosaLearner::correct(const Eigen::Vector3d& x, const Eigen::Vector3d& input,
                                       bool goal_pressed) {
  ILOSA_DEMAND(trained());
  require(x.allFinite() && input.allFinite(), "correct: x and u must be finite");
  CorrectionResult result;
  const bool goal = goal_pressed && config_.goal_labelling;
  if (!goal && !is_feedback(input, config_.feedback_dead_band)) return result;
  if (!have_prediction_ || x != last_x_) predict_at(x);
  result.feedback = true;
  ++counters_.feedback_steps;
  if (goal) {
    // The goal: no attractor distance, the highest stiffness increment.
    result.increments.attractor_distance_m = -predicted_distance_;
    result.increments.stiffness_n_per_m =
        (config_.max_stiffness_increment_n_per_m - predicted_increment_.array()).matrix();
    ++counters_.goal_labels;
  } else {
    result.increments = interpret_feedback(
        input, predicted_distance_, unshaped_stiffness_, config_.attractor_distance_limit_m,
        config_.mean_stiffness_n_per_m + config_.stiffness_comparison_tolerance_n_per_m);
  }
  const double noise = policy_gp_->observation_noise();
  const double prior = policy_gp_->kernel().prior_variance() + noise;
  const bool uncertain =
      (prediction_.noisy_variance - noise) / (prior - noise) > config_.add_point_threshold;
  new_target_ << result.increments.attractor_distance_m, result.increments.stiffness_n_per_m;
  if (uncertain || rule_->always_adds_points()) {
    new_target_.head<3>() += predicted_distance_;
    new_target_.tail<3>() += predicted_increment_;
    Eigen::Map<Eigen::MatrixXd> target_row(new_target_.data(), 1, kOutputs);
    clip_targets(target_row);
    add_point(x, new_target_);
    ++counters_.additions;
    result.added_point = true;
  } else {
    change_targets(new_target_);
    ++counters_.modifications;
    if (goal) ++counters_.goal_modifications;
    result.modified_existing = true;
  }
  have_prediction_ = false;
  return result;
}

void IlosaLearner::clip_targets(Eigen::Ref<Eigen::MatrixXd> Y) const {
  const double limit = config_.attractor_distance_limit_m;
  Y.leftCols(3) = Y.leftCols(3).cwiseMax(-limit).cwiseMin(limit);
  Y.rightCols(3) = Y.rightCols(3)
                       .cwiseMax(config_.min_stiffness_target_n_per_m)
                       .cwiseMin(config_.max_stiffness_target_n_per_m);
}

void IlosaLearner::add_point(const Eigen::Vector3d& x, const Eigen::Ref<const Eigen::VectorXd>& y) {
  const Eigen::Index nearest = nearest_;
  if (n_ + 1 > positions_.rows()) {
    const Eigen::Index capacity = gp::grown_capacity(n_ + 1, positions_.rows());
    gp::grow_rows(positions_, capacity, n_);
    gp::grow_rows(Y_, capacity, n_);
    gp::grow_rows(orientations_, capacity, n_);
    gp::grow_rows(gripper_, capacity, n_);
    resize_workspaces(capacity);
  }
  policy_gp_->append(x, y);
  positions_.row(n_) = x.transpose();
  Y_.row(n_) = y.transpose();
  // A new point keeps the orientation and gripper width of the sample it was most like.
  orientations_.row(n_) = orientations_.row(nearest);
  gripper_(n_) = gripper_(nearest);
  ++n_;
}

// How a clipped rank-one change w εᵀ reaches the GP, per output column, in the cheapest of
// three ways:
//  * rank-one: w ε_c, except in the few rows that clipping changed;
//  * sparse: only a few rows changed at all (ΔK targets held at a limit clip back everywhere);
//  * general: clipping touched many rows but left others changed (one K⁻¹ product).
// Rows outside a rank-one or sparse description are corrected one by one with a column of
// K⁻¹ (O(N P) each); the general columns go through one matrix-vector product each.
struct IlosaLearner::ClippedChange {
  Eigen::Matrix<double, kOutputs, 1> rank_one_epsilon;  // ε, 0 in the columns not rank one
  std::array<bool, kOutputs> general{};
  bool any_general = false;
};

CorrectionContext IlosaLearner::correction_context() {
  const double prior = policy_gp_->kernel().prior_variance() + policy_gp_->observation_noise();
  // A(ξ, x)ᵀ = c(x) with μ(x) = c(x)ᵀY. A regressor with point weights (the exact GP's
  // (K + σn² I)⁻¹k*) computed it in the step at x (predict_at); the others compute it here
  // (sparse: O(N M), compact: one sparse solve). A rule that does not read them gets NaNs
  // (resize_workspaces), so that a misuse shows.
  if (!point_weights_ && rule_->uses_posterior_weights())
    policy_gp_->mean_weights(last_x_, mean_weights_.head(n_));
  return CorrectionContext{k_star_.head(n_),
                           point_weights_
                               ? policy_gp_->last_point_weights()
                               : Eigen::Ref<const Eigen::VectorXd>(mean_weights_.head(n_)),
                           prior};
}

bool IlosaLearner::propose_target_change(const CorrectionContext& context,
                                         const Eigen::Ref<const Eigen::VectorXd>& epsilon) {
  auto dY = dY_.topRows(n_);
  auto w = w_.head(n_);
  const bool rank_one = rule_->target_direction(context, w);
  if (rank_one) {
    dY.noalias() = w * epsilon.transpose();
  } else {
    rule_->target_change(context, epsilon, dY);
  }
  return rank_one;
}

IlosaLearner::ClippedChange IlosaLearner::describe_clipped_change(
    const Eigen::Ref<const Eigen::VectorXd>& epsilon) {
  const auto dY = dY_.topRows(n_);  // the clipped targets
  const auto Y = Y_.topRows(n_);
  const auto unclipped = unclipped_.topRows(n_);
  const Eigen::Index few_rows = std::max<Eigen::Index>(1, n_ / 16);
  ClippedChange change;
  change.rank_one_epsilon = epsilon;
  for (Eigen::Index c = 0; c < kOutputs; ++c) {
    Eigen::Index clipped = 0, changed = 0;
    for (Eigen::Index j = 0; j < n_; ++j) {
      clipped += dY(j, c) != unclipped(j, c);
      changed += dY(j, c) != Y(j, c);
    }
    if (clipped <= changed && clipped <= few_rows) continue;  // rank-one
    change.rank_one_epsilon(c) = 0;
    change.general[c] = changed > few_rows;
    change.any_general = change.any_general || change.general[c];
  }
  clipped_rows_.clear();
  for (Eigen::Index j = 0; j < n_; ++j) {
    for (Eigen::Index c = 0; c < kOutputs; ++c) {
      if (change.general[c]) continue;
      const bool described =
          change.rank_one_epsilon(c) != 0 ? dY(j, c) == unclipped(j, c) : dY(j, c) == Y(j, c);
      if (!described) {
        clipped_rows_.push_back(j);
        break;
      }
    }
  }
  return change;
}

void IlosaLearner::apply_clipped_change(const CorrectionContext& context,
                                        const ClippedChange& change) {
  const auto dY = dY_.topRows(n_);  // the change made
  const auto w = w_.head(n_);
  if (!change.rank_one_epsilon.isZero()) {
    // A rule's solved direction K⁻¹w comes from the point weights K⁻¹k*.
    auto K_inverse_w = solved_w_.head(n_);
    if (point_weights_ && rule_->solved_direction(context, K_inverse_w)) {
      policy_gp_->add_solved_rank_one_to_targets(w, K_inverse_w, change.rank_one_epsilon);
    } else {
      policy_gp_->add_rank_one_to_targets(w, change.rank_one_epsilon);  // exact: α += K⁻¹w εᵀ
    }
  }
  for (const Eigen::Index j : clipped_rows_) {
    extra_row_ = dY.row(j).transpose() - w(j) * change.rank_one_epsilon;
    for (Eigen::Index c = 0; c < kOutputs; ++c) {
      if (change.general[c]) extra_row_(c) = 0;
    }
    policy_gp_->add_to_target_row(j, extra_row_);
  }
  if (change.any_general) {
    auto general_change = unclipped_.topRows(n_);  // workspace: the general columns of dY only
    for (Eigen::Index c = 0; c < kOutputs; ++c) {
      if (change.general[c]) {
        general_change.col(c) = dY.col(c);
      } else {
        general_change.col(c).setZero();
      }
    }
    policy_gp_->add_to_targets(general_change);  // the exact GP skips the zero columns
  }
}

void IlosaLearner::change_targets(const Eigen::Ref<const Eigen::VectorXd>& epsilon) {
  const CorrectionContext context = correction_context();
  const bool rank_one = propose_target_change(context, epsilon);
  // Clip the updated targets to the output limits; dY becomes the change actually made.
  auto Y = Y_.topRows(n_);
  auto dY = dY_.topRows(n_);
  auto unclipped = unclipped_.topRows(n_);
  unclipped = Y + dY;
  dY = unclipped;
  clip_targets(dY);
  if (!rank_one) {
    dY -= Y;
    Y += dY;
    policy_gp_->add_to_targets(dY);
    return;
  }
  const ClippedChange change = describe_clipped_change(epsilon);
  dY -= Y;
  Y += dY;
  apply_clipped_change(context, change);
}

Eigen::Vector4d IlosaLearner::sample_orientation(Eigen::Index i) const {
  require(i >= 0 && i < n_, "sample_orientation: index ", i, " outside the database of ", n_);
  return orientations_.row(i).transpose();
}

LearnerState IlosaLearner::state() const {
  require(trained(), "state: the learner is not trained");
  LearnerState s;
  s.attractor_kernel_spec = policy_gp_->kernel().to_string();
  s.inducing_inputs_m = policy_gp_->inducing_inputs();
  s.positions_m = positions_.topRows(n_);
  s.attractor_targets_m = Y_.topRows(n_).leftCols(3);
  s.stiffness_targets = Y_.topRows(n_).rightCols(3);
  s.orientations = orientations_.topRows(n_);
  s.gripper_width_m = gripper_.head(n_);
  s.stabilizer_gain = stabilizer_->gain();
  if (nullspace_gp_) {
    s.nullspace_kernel_spec = nullspace_gp_->kernel().to_string();
    s.nullspace_positions_m = nullspace_positions_;
    s.nullspace_joints_rad = nullspace_joints_;
    s.nullspace_inducing_inputs_m = nullspace_gp_->inducing_inputs();
  }
  s.counters = counters_;
  return s;
}

}  // namespace ilosa::learners
