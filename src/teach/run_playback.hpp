#pragma once
// A recorded run of `ilosa run` / `ilosa paper` for playback in the page (`ilosa view`): the
// run folder's metrics.json (which task, with which parameters), timeseries.csv (one row per
// policy tick: phase, episode, t, joints, TCP, attractor, stiffness, variance, input, goal,
// contact and disturbance forces; experiments/timeseries.hpp) and model.json (the model the run
// saved, whose fields the page shows under the TCP).
//
// The time series has no poses of the task's objects: they are drawn where the scene starts.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "learners/ilosa_learner.hpp"
#include "teach/scene_json.hpp"

namespace ilosa::teach {

class RunPlayback {
 public:
  /// Reads RUN_DIR; throws ilosa::InvalidInput naming the file (and the field) that is missing
  /// or wrong.
  explicit RunPlayback(const std::string& run_dir);
  ~RunPlayback();
  RunPlayback(const RunPlayback&) = delete;
  RunPlayback& operator=(const RunPlayback&) = delete;

  Eigen::Index rows() const { return values_.rows(); }
  /// {"view": true, "run", "task", "rows", "period_s", "metrics", "episodes" [{phase, episode,
  /// first, last}], "n_data"}: what the page needs to set up its slider.
  const nlohmann::json& summary() const { return summary_; }
  /// The scene as the run's task builds it (scene_json).
  const nlohmann::json& scene() const { return scene_; }
  /// Row `row` as a frame the page draws, with the keys of the live state stream where they
  /// mean the same (`phase` "interaction" / "evaluation", `t`, `tcp`, `attractor`, `stiffness`,
  /// `variance`, `prior_variance`, `teleop`, `links`, …) and the run's own (`row`, `episode`,
  /// `goal`, `contact_force`, `disturbance`). Throws InvalidInput for a row out of range.
  nlohmann::json frame(Eigen::Index row) const;
  /// The saved model's field slice under the TCP of row `row` (FieldSlice::at).
  nlohmann::json field(Eigen::Index row) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::MatrixXd values_;
  nlohmann::json summary_;
  nlohmann::json scene_;
};

}  // namespace ilosa::teach
