#include "experiments/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "common/errors.hpp"
#include "common/math_constants.hpp"
#include "control/simbody_panda.hpp"
#include "experiments/episode_metrics.hpp"
#include "experiments/reflex_record.hpp"
#include "experiments/teacher_selection.hpp"
#include "gp/dense_cholesky.hpp"
#include "learners/model_file.hpp"
#include "session/impedance_conversion.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/teacher.hpp"

namespace ilosa::experiments {
namespace {

/// A roll-out may end early once the task has been done (success, at rest) for this long.
constexpr double kDoneHoldS = 1.0;
/// The robot advances in chunks of this length between checks of the task's progress.
constexpr double kChunkS = 0.1;

learners::Demonstration to_demonstration(const tasks::DemonstrationRecording& r) {
  learners::Demonstration d;
  d.time_s = r.time_s;
  d.positions_m = r.positions_m;
  d.orientations = r.orientations;
  d.gripper_width_m = r.gripper_width_m;
  d.joints_rad = r.joints_rad;
  return d;
}

tasks::ParameterMap task_parameters(const nlohmann::json& object) {
  tasks::ParameterMap map;
  for (auto it = object.begin(); it != object.end(); ++it) map[it.key()] = it->get<double>();
  return map;
}

// A seed for roll-out k's disturbance, distinct per run seed and roll-out (splitmix64 mix).
std::uint64_t disturbance_seed(std::uint64_t seed, int rollout) {
  return splitmix64_mix(seed * kSplitMix64Increment + static_cast<std::uint64_t>(rollout) + 1);
}

// The disturbance source also reports what it pushed, for the time series.
class RecordedDisturbance final : public control::TcpWrenchSource {
 public:
  explicit RecordedDisturbance(const control::RandomForceDisturbance::Options& o) : inner_(o) {}
  control::Vector6d wrench(const control::RobotState& state) override {
    last_ = inner_.wrench(state);
    return last_;
  }
  Eigen::Vector3d force() const { return last_.head<3>(); }

 private:
  control::RandomForceDisturbance inner_;
  control::Vector6d last_ = control::Vector6d::Zero();
};

class Episode {
 public:
  Episode(const PlannedRun& run, const ProgressSink& progress)
      : run_(run), config_(run.config), progress_(progress) {}

  EpisodeOutput run() {
    const auto start = std::chrono::steady_clock::now();
    const bool own_demonstration_scene = !config_.teacher.demonstration_task_parameters.empty();
    build_scene(demonstration_task_parameters(config_));
    make_teacher();
    demonstrate_and_train();
    if (own_demonstration_scene) {
      // The scene changes after the demonstrations; the person now corrects in the new one
      // (the demonstration scene stays alive: nothing refers to it any more).
      retire_scene();
      build_scene(config_.task_parameters);
      make_teacher();
    }
    interact();
    evaluate();

    EpisodeOutput out;
    out.record.id = run_.id();
    out.record.group = run_.group;
    out.record.variant = run_.variant;
    out.record.sweep_point = run_.sweep_point;
    out.record.seed = run_.seed;
    out.record.config = config_.to_json();
    out.record.config["teacher"]["profile_used"] = profile_used_;
    out.record.metrics = metrics_.finish(*learner_, recorder_, config_, task_->intent(0).loops > 1);
    add_reflex_metrics(reflexes_, out.record.metrics);
    add_motion_peak_metrics(eval_motion_peaks_, interaction_motion_peaks_, out.record.metrics);
    out.record.metrics["eval_peak_external_force_n"] = peak_external_force_eval_n_;
    out.record.metrics["interaction_peak_external_force_n"] = peak_external_force_interaction_n_;
    out.record.reflexes = reflexes_to_json(reflexes_);
    out.record.text_metrics["policy_sha256"] = policy_sha256_;
    out.loops = metrics_.loops_table();
    out.record.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.timeseries = recorder_.table();
    out.learner = std::move(learner_);
    return out;
  }

 private:
  void say(const std::string& line) const {
    if (progress_) progress_(run_.id() + ": " + line);
  }

  void make_teacher() {
    teacher_ = std::make_unique<tasks::ScriptedTeacher>(
        *task_, teacher_for_run(config_.teacher, run_.seed_index), run_.seed);
    profile_used_ = teacher_->profile().name;
  }

  // Keeps the current scene alive (a teacher or the recorder may still refer to it) but
  // unused.
  void retire_scene() {
    retired_teachers_.push_back(std::move(teacher_));
    retired_tasks_.push_back(std::move(task_));
    retired_robots_.push_back(std::move(robot_));
  }

  void build_scene(const nlohmann::json& parameters) {
    task_ = tasks::make_task(config_.task, task_parameters(parameters));
    robot_ = std::make_unique<control::SimbodyPanda>(
        robot_options_for_run(task_->robot_options(), config_.robot));
    task_->build_scene(*robot_);
  }

  void demonstrate_and_train() {
    std::vector<learners::Demonstration> demos;
    for (int i = 0; i < config_.teacher.demonstrations; ++i) {
      task_->reset(*robot_);
      const double t_start = robot_->state().time_s;
      const auto recording = teacher_->demonstrate(*robot_, i);
      if (robot_->reflex()) {
        // The arm stopped under the person's hand: the demonstration is what was recorded up
        // to there (the next reset is the error recovery).
        control::Reflex r = *robot_->reflex();
        r.at_s -= t_start;
        ReflexEvent event;
        event.demonstration = true;
        event.episode = i;
        event.reflex = r;
        reflexes_.push_back(event);
        say("reflex during demonstration " + std::to_string(i + 1) + ": " + r.limit);
      }
      metrics_.add_demonstration(recording);
      demos.push_back(to_demonstration(recording));
    }
    say("recorded " + std::to_string(demos.size()) + " demonstration(s), " +
        std::to_string(metrics_.demo_time_s()) + " s");
    learner_ = std::make_unique<learners::IlosaLearner>(config_.learner);
    const auto t0 = std::chrono::steady_clock::now();
    learner_->train(learners::build_training_set(demos, config_.learner.resampling_step));
    metrics_.set_training_s(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    command_ = learner_->make_command();
  }

  // One roll-out from the task's start; `teach` lets the teacher correct. Returns whether the
  // teacher corrected the policy: feedback other than goal labels. A goal press confirms where the
  // task ends (the teacher presses it on every arrival), so a round with only a goal label is a
  // round the teacher left the policy alone.
  bool rollout(Phase phase, int episode, double duration_s, bool teach,
               RecordedDisturbance* disturbance) {
    task_->reset(*robot_);
    robot_->reset_motion_peaks();
    if (teach) teacher_->begin_episode();
    const double t0 = robot_->state().time_s;
    const long corrections_before = learner_->counters().corrections();
    tasks::TeleopInput input;
    const auto policy = [&](const control::RobotState& s, control::Robot& robot) {
      task_->observe(s, *robot_);
      const tasks::TaskProgress progress = task_->progress();
      const Eigen::Vector4d q(s.Q_WE.w(), s.Q_WE.x(), s.Q_WE.y(), s.Q_WE.z());
      learner_->command(s.p_WE_m, q, command_);
      input = teach ? teacher_->feedback(s, progress) : tasks::TeleopInput{};
      if (input.active()) {
        const auto result = learner_->correct(s.p_WE_m, input.u, input.goal_pressed);
        if (result.added_point || result.modified_existing)
          learner_->command(s.p_WE_m, q, command_);
      }
      robot.set_command(session::to_impedance_command(command_, robot.command()));
      // The external force the robot's collision reflex watches (at the policy rate here; the
      // reflex itself checks every control tick).
      double& peak = phase == Phase::kEvaluation ? peak_external_force_eval_n_
                                                 : peak_external_force_interaction_n_;
      peak = std::max(peak, s.F_ext_hat_WE.head<3>().norm());
      TimeseriesRow row;
      row.phase = phase;
      row.episode = episode;
      row.time_s = s.time_s - t0;
      row.q_rad = s.q_rad;
      row.p_WE_m = s.p_WE_m;
      row.v_WE_mps = s.V_WE.head<3>();
      row.attractor_m = command_.attractor_position_m;
      row.stiffness_n_per_m = command_.stiffness_n_per_m;
      row.variance = command_.variance;
      row.input = input.u;
      row.goal = input.goal_pressed;
      row.contact_force_n = progress.contact_force_W_n;
      if (disturbance != nullptr) row.disturbance_n = disturbance->force();
      recorder_.add(row);
    };
    bool diverged = false;
    double done_since = -1;
    try {
      while (robot_->state().time_s - t0 < duration_s - 1e-9) {
        robot_->run(std::min(kChunkS, duration_s - (robot_->state().time_s - t0)), policy);
        // A reflex aborts the motion: the arm is on its brakes, the roll-out is over.
        if (robot_->reflex()) break;
        const auto p = task_->progress();
        if (p.done && done_since < 0) done_since = robot_->state().time_s;
        if (!p.done) done_since = -1;
        // With random pushes the robot must hold the goal for the whole roll-out.
        if (disturbance == nullptr && done_since >= 0 &&
            robot_->state().time_s - done_since >= kDoneHoldS)
          break;
      }
    } catch (const NumericalError& e) {
      diverged = true;
      say(std::string("roll-out diverged: ") + e.what());
    }
    robot_->clear_tcp_wrench_sources();
    (phase == Phase::kEvaluation ? eval_motion_peaks_ : interaction_motion_peaks_)
        .merge(robot_->motion_peaks());
    tasks::TaskProgress progress = task_->progress();
    last_reflex_ = robot_->reflex().has_value();
    if (last_reflex_) {
      // A roll-out that ends in a reflex is a failure, whatever the task saw before it.
      progress.success = false;
      control::Reflex r = *robot_->reflex();
      r.at_s -= t0;
      reflexes_.push_back({phase, episode, r});
      say("reflex: " + r.limit + (r.joint > 0 ? " of joint " + std::to_string(r.joint) : "") +
          " at " + std::to_string(r.at_s) + " s (" + std::to_string(r.value) + ", limit " +
          std::to_string(r.limit_value) + ")");
    }
    const bool corrected = learner_->counters().corrections() > corrections_before;
    metrics_.add_rollout(phase, episode, progress, robot_->state().time_s - t0, diverged,
                         corrected);
    return corrected;
  }

  void interact() {
    const auto& ic = config_.interaction;
    for (int round = 0; round < ic.max_correction_rounds; ++round) {
      const long before = learner_->counters().feedback_steps;
      const bool corrected = rollout(Phase::kInteraction, round, ic.duration_s, true, nullptr);
      say("round " + std::to_string(round + 1) + ": " +
          std::to_string(learner_->counters().feedback_steps - before) + " feedback steps, " +
          (task_->progress().success ? "success" : "no success"));
      if (!corrected && task_->progress().success && !last_reflex_) break;
    }
  }

  void evaluate() {
    const auto& ec = config_.evaluation;
    if (!ec.task_parameters.empty()) {
      // A fresh scene for the evaluation's parameters; the teaching scene stays alive (the
      // teacher refers to its task) but is not used again.
      retire_scene();
      build_scene(evaluation_task_parameters(config_));
    }
    if (!ec.stabilizer.empty()) learner_->set_stabilizer(ec.stabilizer);
    policy_sha256_ = learners::policy_sha256(*learner_);
    for (int k = 0; k < ec.rollouts; ++k) {
      std::shared_ptr<RecordedDisturbance> disturbance;
      if (ec.disturbance) {
        auto o = ec.disturbance_options;
        const double t_now = robot_->state().time_s;  // the source sees robot time
        o.start_s += t_now;
        o.end_s += t_now;
        o.seed = disturbance_seed(run_.seed, k);
        disturbance = std::make_shared<RecordedDisturbance>(o);
      }
      rollout_with(k, disturbance);
      const auto p = task_->progress();
      say("evaluation " + std::to_string(k + 1) + "/" + std::to_string(ec.rollouts) + ": " +
          (p.success && !last_reflex_ ? "success" : "failure") + ", goal error " +
          std::to_string(p.goal_error_m) + " m");
    }
  }

  void rollout_with(int k, const std::shared_ptr<RecordedDisturbance>& disturbance) {
    if (disturbance) robot_->add_tcp_wrench_source(disturbance);
    rollout(Phase::kEvaluation, k, config_.evaluation.duration_s, false, disturbance.get());
  }

  const PlannedRun& run_;
  const RunConfig& config_;
  ProgressSink progress_;
  std::unique_ptr<tasks::Task> task_;
  std::unique_ptr<control::SimbodyPanda> robot_;
  std::unique_ptr<tasks::ScriptedTeacher> teacher_;
  // Scenes no longer used, in the order they were retired (a teacher before its task).
  std::vector<std::unique_ptr<tasks::ScriptedTeacher>> retired_teachers_;
  std::vector<std::unique_ptr<tasks::Task>> retired_tasks_;
  std::vector<std::unique_ptr<control::SimbodyPanda>> retired_robots_;
  std::string policy_sha256_;
  std::string profile_used_;
  std::unique_ptr<learners::IlosaLearner> learner_;
  learners::Command command_;
  TimeseriesRecorder recorder_;
  EpisodeMetrics metrics_;
  std::vector<ReflexEvent> reflexes_;
  bool last_reflex_ = false;  ///< the last roll-out ended in a reflex
  double peak_external_force_eval_n_ = 0.0;
  control::MotionPeaks eval_motion_peaks_;
  control::MotionPeaks interaction_motion_peaks_;
  double peak_external_force_interaction_n_ = 0.0;
};

}  // namespace

control::SimbodyPandaOptions robot_options_for_run(control::SimbodyPandaOptions task_options,
                                                   const RobotConfig& robot) {
  task_options.controller.max_position_error_m = robot.max_position_error_m;
  // Off by default, as the tasks' own options have it; a config may give the plant the real
  // arm's joint friction (Gaz et al., docs/reference/panda.md).
  task_options.joint_friction = task_options.joint_friction || robot.joint_friction;
  task_options.reflexes = robot.reflexes;
  task_options.collision_thresholds = robot.collision_thresholds;
  return task_options;
}

EpisodeOutput run_episode(const PlannedRun& run, const ProgressSink& progress) {
  // A run's numbers may not depend on the machine's core count: OpenBLAS splits its products
  // over as many threads as there are cores, which changes their round-off (a quick wiping run
  // ended with another goal error and another policy). One BLAS thread per run; the runner
  // runs several runs side by side instead.
  gp::set_blas_threads(1);
  return Episode(run, progress).run();
}

void write_episode(EpisodeOutput& output, const std::string& dir) {
  std::filesystem::create_directories(dir);
  if (output.timeseries.rows() > 0) output.timeseries.write(dir + "/timeseries.csv", 9);
  if (output.loops.rows() > 0) output.loops.write(dir + "/loops.csv", 9);
  if (output.learner) {
    try {
      learners::save_model(*output.learner, dir + "/model.json");
    } catch (const InvalidInput& e) {
      output.record.model_error = e.what();
    }
  }
  // metrics.json last: its presence marks a complete run directory.
  write_run_record(dir + "/metrics.json", output.record);
}

}  // namespace ilosa::experiments
