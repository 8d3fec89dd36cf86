#include "session/teaching_session.hpp"

#include <cmath>
#include <utility>

#include "common/errors.hpp"
#include "learners/model_file.hpp"
#include "session/impedance_conversion.hpp"

namespace ilosa::session {
namespace {

std::string phase_list(Phase phase) { return std::string("(phase ") + phase_name(phase) + ")"; }

std::string vector_text(const Eigen::Vector3d& v) {
  return detail::concat("[", v.x(), ", ", v.y(), ", ", v.z(), "]");
}

std::string input_text(const SessionInput& in) {
  switch (in.kind) {
    case InputKind::kHandForce:
      return "hand force " + vector_text(in.value) + " N";
    case InputKind::kTeleop:
      return "teleop " + vector_text(in.value);
    case InputKind::kGoal:
      return "goal";
    case InputKind::kGripper:
      return detail::concat("gripper ", in.value.x(), " m");
    case InputKind::kCommand:
      return in.command == SessionCommand::kSave ? "save " + in.path : command_name(in.command);
  }
  return "";
}

}  // namespace

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kIdle:
      return "idle";
    case Phase::kDemonstrate:
      return "demonstrate";
    case Phase::kTrained:
      return "trained";
    case Phase::kRun:
      return "run";
    case Phase::kPaused:
      return "paused";
  }
  return "";
}

TeachingSession::TeachingSession(SessionOptions options, std::unique_ptr<control::Robot> robot,
                                 std::unique_ptr<SessionWorld> world)
    : options_(std::move(options)), robot_(std::move(robot)), world_(std::move(world)) {
  ILOSA_DEMAND(robot_ != nullptr);
  policy_period_s_ = robot_->policy_period_s();
  if (world_) world_->reset();
  view_.robot = robot_->state();
  view_.time_s = view_.robot.time_s;
  output_.gripper_width_m = view_.robot.gripper_width_m;
  recording_decimation_ = std::max(1L, std::lround(options_.recording_period_s / policy_period_s_));
}

TeachingSession::TeachingSession(SessionOptions options) : options_(std::move(options)) {
  require(std::isfinite(options_.policy_period_s) && options_.policy_period_s > 0,
          "session: policy_period_s must be positive, got ", options_.policy_period_s);
  policy_period_s_ = options_.policy_period_s;
  recording_decimation_ = std::max(1L, std::lround(options_.recording_period_s / policy_period_s_));
}

TeachingSession::~TeachingSession() = default;

void TeachingSession::load_learner(std::unique_ptr<learners::IlosaLearner> learner) {
  ILOSA_DEMAND(learner != nullptr);
  require(learner->trained(), "model: the loaded learner is not trained");
  learner_ = std::move(learner);
  command_ = learner_->make_command();
  view_.has_learner = true;
  view_.n_data = learner_->size();
  ++view_.model_version;
  if (view_.phase == Phase::kIdle) set_phase(Phase::kTrained);
}

void TeachingSession::input(const SessionInput& in) {
  in.validate();
  apply(in);
  log_.add_input(tick_, view_.time_s, in);
  view_.last_input = input_text(in);
}

void TeachingSession::apply(const SessionInput& in) {
  switch (in.kind) {
    case InputKind::kHandForce:
      require(world_ != nullptr,
              "hand_force: this robot is guided by a real hand (there is no simulated world)");
      world_->set_hand_force(in.value);
      view_.hand_force_n = in.value;
      break;
    case InputKind::kTeleop:
      view_.teleop = in.value;
      break;
    case InputKind::kGoal:
      require(view_.phase == Phase::kRun, "goal: the goal is labelled while the policy runs ",
              phase_list(view_.phase));
      goal_pending_ = true;
      break;
    case InputKind::kGripper:
      output_.gripper_width_m = in.value.x();
      break;
    case InputKind::kCommand:
      apply_command(in);
      break;
  }
}

void TeachingSession::apply_command(const SessionInput& in) {
  const Phase phase = view_.phase;
  const char* name = command_name(in.command);
  switch (in.command) {
    case SessionCommand::kDemonstrate:
      require(phase == Phase::kIdle || phase == Phase::kTrained, name,
              ": a demonstration starts from idle or trained ", phase_list(phase));
      begin_demonstration();
      break;
    case SessionCommand::kStop:
      require(phase == Phase::kDemonstrate || phase == Phase::kRun || phase == Phase::kPaused, name,
              ": nothing to stop ", phase_list(phase));
      if (phase == Phase::kDemonstrate) {
        end_demonstration();
      } else {
        hold_pending_ = true;
        set_phase(Phase::kTrained);
      }
      break;
    case SessionCommand::kTrain:
      require(phase == Phase::kIdle || phase == Phase::kTrained, name,
              ": training needs the robot at rest, not in ", phase_list(phase));
      require(!demonstrations_.empty(), name, ": record a demonstration first");
      train();
      break;
    case SessionCommand::kRun:
      require(learner_ != nullptr, name, ": train (or load) a model first");
      require(phase == Phase::kTrained || phase == Phase::kPaused, name,
              ": the policy runs from trained or paused ", phase_list(phase));
      if (phase == Phase::kTrained) {
        round_starts_.push_back(learner_->state());
        ++view_.rounds;
      }
      set_phase(Phase::kRun);
      break;
    case SessionCommand::kPause:
      require(phase == Phase::kRun || phase == Phase::kPaused, name, ": only a run pauses ",
              phase_list(phase));
      if (phase == Phase::kRun) hold_pending_ = true;
      set_phase(phase == Phase::kRun ? Phase::kPaused : Phase::kRun);
      break;
    case SessionCommand::kReset:
      if (phase == Phase::kDemonstrate) {
        recording_.clear();
        view_.notice = "demonstration discarded";
      }
      if (world_) {
        world_->set_wrist(false, Eigen::Quaterniond::Identity());
        world_->reset();
        if (robot_) view_.robot = robot_->state();
      }
      goal_pending_ = false;
      hold_pending_ = true;
      set_phase(learner_ ? Phase::kTrained : Phase::kIdle);
      break;
    case SessionCommand::kSave:
      require(learner_ != nullptr, name, ": there is no model yet (train first)");
      if (options_.write_saves) learners::save_model(*learner_, in.path);
      view_.notice = "model saved to " + in.path;
      break;
    case SessionCommand::kUndoLastRound: {
      require(!round_starts_.empty(), name, ": no run to undo");
      require(phase == Phase::kTrained || phase == Phase::kRun || phase == Phase::kPaused, name,
              ": nothing to undo ", phase_list(phase));
      const learners::LearnerConfig config = learner_->config();
      learner_ = std::make_unique<learners::IlosaLearner>(config, round_starts_.back());
      round_starts_.pop_back();
      command_ = learner_->make_command();
      view_.n_data = learner_->size();
      ++view_.model_version;
      hold_pending_ = true;
      set_phase(Phase::kTrained);
      view_.notice = "the last round's corrections were undone";
      break;
    }
  }
}

void TeachingSession::begin_demonstration() {
  recording_.clear();
  demonstration_start_tick_ = tick_;
  if (world_) world_->set_wrist(true, view_.robot.Q_WE);
  view_.demonstration_samples = 0;
  set_phase(Phase::kDemonstrate);
}

void TeachingSession::end_demonstration() {
  if (world_) world_->set_wrist(false, Eigen::Quaterniond::Identity());
  const auto n = static_cast<Eigen::Index>(recording_.size());
  if (n > options_.learner.resampling_step) {
    learners::Demonstration d;
    d.time_s.resize(n);
    d.positions_m.resize(n, 3);
    d.orientations.resize(n, 4);
    d.gripper_width_m.resize(n);
    d.joints_rad.resize(n, control::kNumJoints);
    const double t0 = recording_.front().time_s;
    for (Eigen::Index i = 0; i < n; ++i) {
      const control::RobotState& s = recording_[static_cast<std::size_t>(i)];
      d.time_s(i) = s.time_s - t0;
      d.positions_m.row(i) = s.p_WE_m.transpose();
      d.orientations.row(i) << s.Q_WE.w(), s.Q_WE.x(), s.Q_WE.y(), s.Q_WE.z();
      d.gripper_width_m(i) = s.gripper_width_m;
      d.joints_rad.row(i) = s.q_rad.transpose();
    }
    demonstrations_.push_back(std::move(d));
    view_.demonstrations = static_cast<int>(demonstrations_.size());
    view_.notice =
        detail::concat("demonstration ", demonstrations_.size(), " kept (", n, " samples)");
  } else {
    view_.notice = detail::concat("demonstration discarded: ", n, " samples, more than ",
                                  options_.learner.resampling_step, " are needed");
  }
  recording_.clear();
  hold_pending_ = true;
  set_phase(learner_ ? Phase::kTrained : Phase::kIdle);
}

void TeachingSession::train() {
  auto learner = std::make_unique<learners::IlosaLearner>(options_.learner);
  learner->train(learners::build_training_set(demonstrations_, options_.learner.resampling_step));
  learner_ = std::move(learner);
  command_ = learner_->make_command();
  round_starts_.clear();
  view_.has_learner = true;
  view_.n_data = learner_->size();
  ++view_.model_version;
  hold_pending_ = true;
  view_.notice = detail::concat("trained on ", demonstrations_.size(), " demonstration(s), ",
                                learner_->size(), " points");
  set_phase(Phase::kTrained);
}

void TeachingSession::set_phase(Phase phase) { view_.phase = phase; }

void TeachingSession::advance() {
  ILOSA_DEMAND(robot_ != nullptr);
  const long before = tick_;
  robot_->run(policy_period_s_, [this](const control::RobotState& state, control::Robot& robot) {
    const TickOutput& out = step(state);
    if (robot.mode() != out.mode) robot.set_mode(out.mode);
    robot.set_command(out.command);
    robot.set_gripper_width(out.gripper_width_m);
  });
  // The robot calls the policy once per policy period; the log's ticks count on that.
  ILOSA_DEMAND(tick_ == before + 1);
}

TickOutput TeachingSession::step(const control::RobotState& state) {
  if (!robot_) log_.add_state(tick_, state);
  if (!have_first_state_) {
    have_first_state_ = true;
    if (!robot_) output_.gripper_width_m = state.gripper_width_m;
  }
  if (world_) world_->observe(state);
  if (hold_pending_) {
    output_.command = control::ImpedanceCommand{};
    output_.command.p_WD = state.p_WE_m;
    output_.command.Q_WD = state.Q_WE.normalized();
    hold_pending_ = false;
  }
  view_.last_tick_feedback = false;
  switch (view_.phase) {
    case Phase::kDemonstrate:
      output_.mode = control::ControlMode::kKinesthetic;
      if ((tick_ - demonstration_start_tick_) % recording_decimation_ == 0)
        recording_.push_back(state);
      view_.demonstration_samples = static_cast<long>(recording_.size());
      break;
    case Phase::kRun:
      output_.mode = control::ControlMode::kImpedance;
      run_tick(state);
      break;
    case Phase::kIdle:
    case Phase::kTrained:
    case Phase::kPaused:
      output_.mode = control::ControlMode::kImpedance;
      break;
  }
  if (learner_ && view_.phase != Phase::kRun) {
    // The learner's view where the robot stands, for display (no correction).
    learner_->command(
        state.p_WE_m,
        Eigen::Vector4d(state.Q_WE.w(), state.Q_WE.x(), state.Q_WE.y(), state.Q_WE.z()), command_);
  }
  if (learner_) view_.learner = command_;
  view_.robot = state;
  view_.time_s = state.time_s;
  view_.output = output_;
  ++tick_;
  view_.tick = tick_;
  return output_;
}

void TeachingSession::run_tick(const control::RobotState& state) {
  const Eigen::Vector3d& x = state.p_WE_m;
  const Eigen::Vector4d q(state.Q_WE.w(), state.Q_WE.x(), state.Q_WE.y(), state.Q_WE.z());
  learner_->command(x, q, command_);
  if (goal_pending_ || !view_.teleop.isZero()) {
    const learners::CorrectionResult result = learner_->correct(x, view_.teleop, goal_pending_);
    goal_pending_ = false;
    view_.last_tick_feedback = result.feedback;
    if (result.added_point || result.modified_existing) {
      learner_->command(x, q, command_);
      view_.n_data = learner_->size();
      ++view_.model_version;
    }
  }
  output_.command = to_impedance_command(command_, output_.command);
}

void TeachingSession::finish_log() {
  if (!log_.ended()) log_.add_end(tick_, view_.time_s);
}

}  // namespace ilosa::session
