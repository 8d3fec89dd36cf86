#pragma once
// The metrics of one run, as the paper defines them (Sec. V), collected while the run goes
// (docs/experiments.md, "Metrics", states each definition):
//
//   success_rate          fraction of evaluation roll-outs whose task success test held at the end
//   goal_error_m          mean over evaluation roll-outs of the task's goal error at the roll-out's
//                         last sample (the paper's "goal error": where the motion ended)
//   data_efficiency       the paper's: feedback steps that modified existing data / feedback
//                         steps (absent without feedback); goal presses are feedback steps too
//                         and are counted apart in goal_labels; correction_data_efficiency is the
//                         same ratio without them (goal_modifications of goal_labels)
//   feedback_time_s       learner: feedback steps / control rate (100 Hz)
//   demo_time_s           total duration of the kinesthetic demonstrations
//   total_teaching_time_s demo_time_s + the simulated time of the interaction rounds
//   correction_rounds     interaction rounds in which the teacher corrected the policy (goal
//                         labels aside), with rounds_at_cap (1 when the round cap ended the
//                         teaching: censored)
//   diverged_rollouts     evaluation roll-outs stopped by the simulator's divergence guard
//   demo_peak_speed_mps, demo_mean_speed_mps, eval_peak_speed_mps, eval_mean_speed_mps
//                         how fast the demonstrations and the evaluation moved (SpeedSummary),
//                         and their ratios eval_demo_peak_speed_ratio, eval_demo_mean_speed_ratio
//   periodic tasks        consistency_m over the wiped loops of successful roll-outs, with
//                         consistency_loops (their number); loops_completed, loops_wiped from
//                         the task (task loops about the board's loop centre)
//   + every number of the task's own progress (docs/tasks.md), averaged over the evaluation
//     roll-outs (e.g. speed_at_contact_loss_mps of push-box); the per-loop numbers (loop_<k>_…)
//     go to loops.csv instead (loops_table).
#include <map>
#include <string>
#include <vector>

#include "common/csv_table.hpp"
#include "experiments/experiment_config.hpp"
#include "experiments/metrics.hpp"
#include "experiments/timeseries.hpp"
#include "learners/ilosa_learner.hpp"
#include "tasks/task.hpp"
#include "tasks/teacher.hpp"

namespace ilosa::experiments {

class EpisodeMetrics {
 public:
  void add_demonstration(const tasks::DemonstrationRecording& recording);
  double demo_time_s() const { return demo_time_s_; }
  void set_training_s(double seconds) { training_s_ = seconds; }
  void add_rollout(Phase phase, int episode, const tasks::TaskProgress& progress, double duration_s,
                   bool diverged, bool corrected);
  /// The metrics of the run; `periodic` adds consistency_m and consistency_loops.
  std::map<std::string, double> finish(const learners::IlosaLearner& learner,
                                       const TimeseriesRecorder& series, const RunConfig& config,
                                       bool periodic) const;
  /// The per-loop numbers of the evaluation roll-outs (columns rollout, loop and the task's
  /// loop_<k>_<name> fields); no rows for a task without loops.
  CsvTable loops_table() const;

 private:
  struct Rollout {
    Phase phase;
    int episode;
    tasks::TaskProgress progress;
    double duration_s;
    bool diverged;
    bool corrected;  ///< the teacher corrected the policy (goal labels aside)
  };
  double demo_time_s_ = 0;
  double training_s_ = 0;
  SpeedSummary demo_speed_;
  std::vector<Rollout> rollouts_;
};

/// Whether a task metric is a per-loop number (loop_<k>_<field>); sets k and field if so.
bool per_loop_metric(const std::string& key, int& loop, std::string& field);

}  // namespace ilosa::experiments
