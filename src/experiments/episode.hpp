#pragma once
// One run of an experiment, as the paper runs it with a person (docs/experiments.md, "A run"):
//
//   1. the task's scene on a SimbodyPanda built with the task's robot options;
//   2. the scripted teacher's kinesthetic demonstrations (10 Hz) → learners::Demonstration →
//      build_training_set → IlosaLearner::train; with teacher.demonstration_task_parameters the
//      demonstrations are given in a scene of their own (C: the free board) and the
//      interaction's scene is built afterwards (the obstacle placed after demonstrating);
//   3. up to max_correction_rounds rounds of interaction at the policy rate (100 Hz): the
//      learner commands the impedance controller, the teacher's teleoperation input and goal
//      button go to learner.correct(); the phase ends after a round without correction (goal
//      labels aside) that succeeded;
//   4. evaluation roll-outs without feedback, with the configured random disturbance and the
//      configured stabiliser (policy_sha256 fingerprints the policy they execute);
//   5. the metrics, the time series of phases 3–4 and the trained model.
#include <functional>
#include <memory>
#include <string>

#include "common/csv_table.hpp"
#include "control/simbody_panda.hpp"
#include "experiments/result_files.hpp"
#include "experiments/run_plan.hpp"
#include "learners/ilosa_learner.hpp"

namespace ilosa::experiments {

struct EpisodeOutput {
  RunRecord record;
  CsvTable timeseries;
  CsvTable loops;  ///< per-loop numbers of the evaluation (loops.csv; no rows without loops)
  std::unique_ptr<learners::IlosaLearner> learner;  ///< null if the run failed before training
};

/// Receives one line of progress ("demonstration 1/3 recorded", "round 2: 41 feedback steps").
using ProgressSink = std::function<void(const std::string& line)>;

/// The simulated robot of a run: the task's options (`task_options`, from Task::robot_options)
/// with the config's `robot:` settings applied.
control::SimbodyPandaOptions robot_options_for_run(control::SimbodyPandaOptions task_options,
                                                   const RobotConfig& robot);

/// Runs `run`. Bad input (an unknown task, a bad parameter) throws InvalidInput; a simulation
/// that diverges (NumericalError) is a result: the roll-out fails and `diverged_rollouts` counts
/// it, as the paper counts A′'s diverged runs.
EpisodeOutput run_episode(const PlannedRun& run, const ProgressSink& progress = nullptr);

/// Writes timeseries.csv, loops.csv (periodic tasks), model.json (if trained) and metrics.json
/// into `dir` (created). A model
/// the learners library refuses to write is recorded in record.model_error, not a failed run.
void write_episode(EpisodeOutput& output, const std::string& dir);

}  // namespace ilosa::experiments
