#pragma once
// The ILoSA learner (Franzese et al., IROS 2021; docs/reference/ilosa-algorithm.md): GP policies of
// the attractor distance Δx(x) and the stiffness increment ΔK(x) over the end-effector position, an
// optional null-space GP, and the interactive corrections.
//
//   IlosaLearner learner(learner_preset("reference"));
//   learner.train(build_training_set({read_demonstration_csv("demo.csv")}, 2));
//   auto command = learner.make_command();
//   learner.command(x, current_quaternion, command);   // §4 steps 1, 2, 4–6; allocation-free
//   learner.correct(x, u, goal_pressed);               // §4 step 3: Eq. 5, θ test, Eq. 4 / append
//
// The attractor and stiffness GPs share inputs and the attractor GP's trained kernel (the
// public code trains the stiffness GP's kernel from there too, on zero targets, and lands on the
// same optimum), so they are held as one GP with 6 outputs: Δx (3), then ΔK (3).
// command() then correct() at the same x reuse one prediction, as the control loop does.
//
// The GPs are gp::Regressors made by name from the registry (config.regressor: exact,
// sparse-vfe, sparse-fitc, compact), so every registered regressor works in the learner. The
// update rules need the mean weights c(x) with μ(x) = c(x)ᵀY (Regressor::mean_weights); the exact
// GP computes them, K⁻¹k*, in every control step, so for it the learner keeps a typed pointer and
// reads them (and applies a kernel-scaled change as an O(N P) solved rank-one update) instead of
// recomputing: the exact path costs what it did before the interface.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gp/exact_gp.hpp"
#include "gp/regressor.hpp"
#include "learners/demonstration.hpp"
#include "learners/feedback_interpretation.hpp"
#include "learners/hyperparameter_training.hpp"
#include "learners/impedance_shaping.hpp"
#include "learners/learner_config.hpp"
#include "learners/stabilizer.hpp"
#include "learners/update_rule.hpp"

namespace ilosa::learners {

/// What the learner sends to the impedance controller at one control step.
struct Command {
  Eigen::Vector3d attractor_position_m = Eigen::Vector3d::Zero();  ///< x + Δx
  Eigen::Vector3d attractor_distance_m = Eigen::Vector3d::Zero();  ///< Δx after §8
  Eigen::Vector4d orientation = Eigen::Vector4d(1, 0, 0, 0);       ///< (w, x, y, z), slerped
  Eigen::Vector3d stiffness_n_per_m = Eigen::Vector3d::Zero();     ///< after §8 and Eq. 7
  double rotational_stiffness_nm_per_rad = 0;                      ///< scaled like K (Eq. 7)
  Eigen::VectorXd nullspace_configuration_rad;  ///< J joints, empty without a null-space GP
  double nullspace_stiffness_nm_per_rad = 0;    ///< 0 without a null-space GP
  double gripper_width_m = 0;                   ///< of the most correlated sample
  double variance = 0;                          ///< Σ(x), noisy, of the attractor GP
  double prior_variance = 0;                    ///< Σ_max
  Eigen::Vector3d stabilizing_force_n = Eigen::Vector3d::Zero();  ///< f_stable (Eq. 6)
  // The predictions before §8, which correct() interprets:
  Eigen::Vector3d predicted_attractor_distance_m = Eigen::Vector3d::Zero();  ///< clipped μ_Δx
  Eigen::Vector3d predicted_stiffness_increment_n_per_m = Eigen::Vector3d::Zero();  ///< clipped ΔK
  Eigen::Vector3d unshaped_stiffness_n_per_m = Eigen::Vector3d::Zero();  ///< clip(K_mean + ΔK)
  Eigen::Index most_correlated_sample = 0;                               ///< argmax_j k*(ξ_j, x)
};

/// What one correct() call did.
struct CorrectionResult {
  bool feedback = false;           ///< input above the dead-band, or a goal label
  bool added_point = false;        ///< the database grew by x
  bool modified_existing = false;  ///< existing targets were changed (the point was certain)
  FeedbackIncrements increments;   ///< ε of the attractor and stiffness GPs
};

/// Data-efficiency and feedback-time bookkeeping (§6).
struct LearnerCounters {
  long feedback_steps = 0;      ///< correct() calls that carried feedback
  long modifications = 0;       ///< … of which changed existing targets
  long additions = 0;           ///< … of which added a point
  long goal_labels = 0;         ///< … of which were goal labels
  long goal_modifications = 0;  ///< … goal labels that changed existing targets
  /// Feedback steps that were corrections: the teleoperation input above the dead-band, goal
  /// labels set apart.
  long corrections() const { return feedback_steps - goal_labels; }
  /// modifications / feedback_steps (1 before any feedback).
  double data_efficiency() const;
  /// The paper's ratio over the person's corrections alone (goal presses set apart):
  /// (modifications − goal_modifications) / corrections(); 1 before any.
  double correction_data_efficiency() const;
  /// feedback_steps / control_rate_hz.
  double feedback_time_s(double control_rate_hz) const;
};

/// Everything that defines a trained learner, as saved in a model file.
struct LearnerState {
  std::string attractor_kernel_spec;      ///< trained kernel (the stiffness GP shares it)
  Eigen::MatrixXd positions_m;            ///< N × 3
  Eigen::MatrixXd attractor_targets_m;    ///< N × 3
  Eigen::MatrixXd stiffness_targets;      ///< N × 3
  Eigen::MatrixXd orientations;           ///< N × 4
  Eigen::VectorXd gripper_width_m;        ///< N
  double stabilizer_gain = 0;             ///< α
  std::string nullspace_kernel_spec;      ///< empty without a null-space GP
  Eigen::MatrixXd nullspace_positions_m;  ///< M × 3
  Eigen::MatrixXd nullspace_joints_rad;   ///< M × J
  /// sparse-vfe, sparse-fitc: the inducing inputs of the policy and null-space GPs (M × 3), so
  /// that a restored learner fits with the same ones; empty for the other regressors (and in
  /// old model files, where the regressor then chooses them again by its selection rule).
  Eigen::MatrixXd inducing_inputs_m;
  Eigen::MatrixXd nullspace_inducing_inputs_m;
  LearnerCounters counters;
  /// Sizes agree, values are finite, quaternions are unit; InvalidInput naming the field.
  void validate() const;
};

class IlosaLearner {
 public:
  explicit IlosaLearner(LearnerConfig config);
  /// Restores a trained learner (no training; the GPs are fitted to the saved databases).
  IlosaLearner(LearnerConfig config, const LearnerState& state);
  IlosaLearner(const IlosaLearner&) = delete;
  IlosaLearner& operator=(const IlosaLearner&) = delete;

  /// Trains the attractor kernel (and the null-space kernel if there is joint data) with the
  /// configured optimiser, fits the GPs and calibrates the stabiliser.
  HyperparameterTrainingSummary train(const TrainingSet& data);

  /// A Command sized for this learner (call after train or restore).
  Command make_command() const;
  /// §4 steps 1, 2 and 4–6 at position x with the robot's current orientation (w, x, y, z).
  void command(const Eigen::Vector3d& x, const Eigen::Vector4d& current_orientation, Command& out);
  /// §4 step 3: interprets the input u ∈ [−1, 1]³ (and the goal button) at x and updates the
  /// databases. Uses the prediction of the last command() if it was at the same x.
  CorrectionResult correct(const Eigen::Vector3d& x, const Eigen::Vector3d& input,
                           bool goal_pressed);

  /// Executes with another stabiliser (an execution component: the databases and the policy stay
  /// as taught). The same name keeps the calibrated one; another one is calibrated on the
  /// current policy GP. Throws InvalidInput for an unknown name.
  void set_stabilizer(const std::string& name);

  bool trained() const { return policy_gp_->size() > 0; }
  Eigen::Index size() const { return n_; }
  const LearnerConfig& config() const { return config_; }
  const LearnerCounters& counters() const { return counters_; }
  double stabilizer_gain() const { return stabilizer_->gain(); }
  const kernels::Kernel& attractor_kernel() const { return policy_gp_->kernel(); }
  /// The policy GP (attractor and stiffness outputs), e.g. for its name or inducing inputs.
  const gp::Regressor& policy_regressor() const { return *policy_gp_; }
  bool has_nullspace() const { return nullspace_gp_ != nullptr; }
  /// The orientation (w, x, y, z) stored with database sample i.
  Eigen::Vector4d sample_orientation(Eigen::Index i) const;
  /// A copy of the state, for saving.
  LearnerState state() const;

 private:
  void fit_policy(const kernels::Kernel& kernel, const Eigen::MatrixXd& inducing_inputs);
  void fit_nullspace(const kernels::Kernel& kernel, const Eigen::MatrixXd& inducing_inputs);
  void resize_workspaces(Eigen::Index capacity);
  void predict_at(const Eigen::Vector3d& x);
  void add_point(const Eigen::Vector3d& x, const Eigen::Ref<const Eigen::VectorXd>& y);
  /// Changes the policy GP's targets by the rule's answer to the correction ε, clipped to the
  /// output limits, in the cheapest way the clipping leaves (ClippedChange).
  void change_targets(const Eigen::Ref<const Eigen::VectorXd>& epsilon);
  struct ClippedChange;
  /// The rule's inputs at the last step: k*, the posterior weights c(x), Σ_max.
  CorrectionContext correction_context();
  /// The rule's change of the targets into dY_ (and its direction w_ when it is rank one w εᵀ,
  /// which it returns).
  bool propose_target_change(const CorrectionContext& context,
                             const Eigen::Ref<const Eigen::VectorXd>& epsilon);
  /// How the clipped targets in dY_ differ from the rank-one change (clipped_rows_ too).
  ClippedChange describe_clipped_change(const Eigen::Ref<const Eigen::VectorXd>& epsilon);
  /// Applies the change dY_ (already added to Y_) to the GP as `change` describes it.
  void apply_clipped_change(const CorrectionContext& context, const ClippedChange& change);
  void clip_targets(Eigen::Ref<Eigen::MatrixXd> Y) const;

  LearnerConfig config_;
  ForceSplit force_split_;
  std::unique_ptr<UpdateRule> rule_;
  std::unique_ptr<Stabilizer> stabilizer_;
  LearnerCounters counters_;

  // Databases (capacity-grown; the first n_ rows are valid). Y_ is N × 6: Δx then ΔK.
  Eigen::Index n_ = 0;
  Eigen::MatrixXd positions_, Y_, orientations_;
  Eigen::VectorXd gripper_;
  std::unique_ptr<gp::Regressor> policy_gp_;
  bool point_weights_ = false;  // policy_gp_->has_point_weights(): its K⁻¹k* of each step
  std::unique_ptr<kernels::Kernel> kernel_;  // the policy kernel, for k* (own scratch)

  std::unique_ptr<gp::Regressor> nullspace_gp_;
  Eigen::MatrixXd nullspace_positions_, nullspace_joints_;

  // The last prediction (at last_x_) and workspaces.
  bool have_prediction_ = false;
  Eigen::Vector3d last_x_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d last_orientation_ = Eigen::Vector4d(1, 0, 0, 0);
  gp::PointPrediction prediction_, nullspace_prediction_;
  Eigen::Vector3d predicted_distance_, predicted_increment_, unshaped_stiffness_;
  Eigen::Index nearest_ = 0;
  Eigen::VectorXd k_star_, w_, solved_w_, mean_weights_;
  Eigen::MatrixXd dY_, unclipped_;
  Eigen::VectorXd extra_row_;
  std::vector<Eigen::Index> clipped_rows_;
  Eigen::VectorXd new_target_;
};

}  // namespace ilosa::learners
