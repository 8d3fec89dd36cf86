#pragma once
// The metrics of one run, as the paper defines them (Sec. V), collected while the run goes:
//
//   success_rate          fraction of evaluation roll-outs whose task success test held at the end
//   goal_error_m          mean over evaluation roll-outs of the task's final goal error
//   data_efficiency       learner: modifications / feedback steps (absent without feedback)
//   feedback_time_s       learner: feedback steps / control rate (100 Hz)
//   demo_time_s           total duration of the kinesthetic demonstrations
//   total_teaching_time_s demo_time_s + the simulated time of the interaction rounds
//   correction_rounds     interaction rounds in which the teacher gave feedback
//   consistency_m         periodic tasks: largest RMSE between two loops of the evaluation
//                         roll-outs (from first contact on), with loops_completed
//   diverged_rollouts     evaluation roll-outs stopped by the simulator's divergence guard
//   + every number of the task's own progress (docs/tasks.md), averaged over the evaluation
//     roll-outs (e.g. peak_speed_after_contact_loss_mps of push-box, released of unplug)
#include <map>
#include <string>
#include <vector>

#include "experiments/experiment_config.hpp"
#include "experiments/timeseries.hpp"
#include "learners/ilosa_learner.hpp"
#include "tasks/task.hpp"

namespace ilosa::experiments {

class EpisodeMetrics {
 public:
  void add_demonstration(double duration_s) { demo_time_s_ += duration_s; }
  double demo_time_s() const { return demo_time_s_; }
  void set_training_s(double seconds) { training_s_ = seconds; }
  void add_rollout(Phase phase, int episode, const tasks::TaskProgress& progress, double duration_s,
                   bool diverged, bool feedback);
  /// The metrics of the run; `periodic` adds consistency_m and loops_completed.
  std::map<std::string, double> finish(const learners::IlosaLearner& learner,
                                       const TimeseriesRecorder& series, const RunConfig& config,
                                       bool periodic) const;

 private:
  struct Rollout {
    Phase phase;
    int episode;
    tasks::TaskProgress progress;
    double duration_s;
    bool diverged;
    bool feedback;
  };
  double demo_time_s_ = 0;
  double training_s_ = 0;
  std::vector<Rollout> rollouts_;
};

/// Consistency of the evaluation roll-outs' loops: the TCP positions from the first sample with
/// a contact force of at least `contact_n` on, split into loops in the plane of their two
/// principal directions; {consistency_m, loops}. NaN and 0 without two loops.
std::pair<double, int> loop_consistency(const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                        const Eigen::Ref<const Eigen::MatrixXd>& contact_forces,
                                        double contact_n = 1.0);

}  // namespace ilosa::experiments
