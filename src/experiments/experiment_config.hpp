#pragma once
// One experiment as a YAML file (docs/experiments.md has the whole schema):
//
//   name: A2-unplug-disturbance
//   task: {name: unplug, parameters: {release_force_n: 30}}
//   teacher: {profile: expert, demonstrations: 1}        # profile may be a list: one per user
//   learner: {preset: default, update_rule: pseudo-inverse}   # any LearnerConfig field
//   robot: {max_position_error_m: 0.05}                  # controller options the runner sets
//   interaction: {max_correction_rounds: 3, duration_s: 12}
//   evaluation: {rollouts: 1, duration_s: 12, disturbance: {mean_n: 10, stddev_n: 5}}
//   seeds: [1, 2, 3, 4, 5]                               # or {first: 1, count: 5}
//   variants: {prior-on: {}, prior-off: {learner: {stabilizer: none}}}   # merge patches
//   sweep: {learner.attractor_kernel: [ilosa, "matern52"]}              # dotted path: values
//   quick: {seeds: [1], interaction: {duration_s: 4}}    # merge patch of the whole file (--quick)
//   skip: [{reason: …, when: {…}, unless: {…}}]          # combinations not run (skip_rules.hpp)
//   atlas: {…}                                           # how `ilosa atlas` reports (report layer)
//
// A sweep axis is a dotted path with a list of values, or a factor name with named levels, each
// a merge patch of the run part (`kernel: {rbf-ard: {learner: {attractor_kernel: …}}}`): the
// group label and the sweep point then carry the level's name.
//
// A run's configuration is the file's run part (task … evaluation) patched by its variant and
// set at its sweep point; it is parsed into RunConfig, and every error names the field path and
// the value (`variants.prior-off.learner.add_point_threshold: must be in (0, 1), got 1.5`).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/external_forces.hpp"
#include "control/reflexes.hpp"
#include "experiments/skip_rules.hpp"
#include "learners/learner_config.hpp"

namespace ilosa::experiments {

/// Upper limits of the counts an experiment config may ask for, checked when it is read. Each
/// is far beyond what a study runs (the paper's largest, D, is 15 seeds × 1 roll-out × ≤ 10
/// rounds) and keeps a slip (an extra three zeros) from starting days of work or an allocation
/// that cannot succeed.
inline constexpr int kMaxCorrectionRounds = 1000;  ///< interaction.max_correction_rounds
inline constexpr int kMaxRollouts = 1000;          ///< evaluation.rollouts
inline constexpr int kMaxSeeds = 100000;           ///< seeds.count, and entries of a seed list
/// Runs in one plan (variants × sweep points × seeds).
inline constexpr std::size_t kMaxPlannedRuns = 1000000;
inline constexpr int kMaxDemonstrations = 20;  ///< teacher.demonstrations
/// Simulated length of an interaction round or an evaluation roll-out (s).
inline constexpr double kMinPhaseDurationS = 0.01;
inline constexpr double kMaxPhaseDurationS = 3600;
/// robot.max_position_error_m (m): from a millimetre to beyond any reach (B's "unbounded").
inline constexpr double kMinPositionErrorClipM = 1e-3;
inline constexpr double kMaxPositionErrorClipM = 10;

struct TeacherConfig {
  /// Teacher profile names; with several, run k of a variant (seed index k) is taught by
  /// profiles[k mod size] — the simulated users of experiment D.
  std::vector<std::string> profiles{"expert"};
  /// Kinesthetic demonstrations before training (the paper's A: 1 or 3).
  /// Range: [1, kMaxDemonstrations].
  int demonstrations = 1;
  /// Overrides of the profile's numeric fields (tasks::TeacherProfile names, e.g. input_noise).
  nlohmann::json parameters = nlohmann::json::object();
  /// Seed of the user population for the profile name `population`: run k is taught by
  /// tasks::sample_user(k, population_seed) (experiment D's 15 participants).
  std::uint64_t population_seed = 1;
  /// Task parameters of the scene the demonstrations are given in (a patch over
  /// task.parameters; empty: the run's scene). Experiment C's obstacle variant demonstrates the
  /// free loop and places the shelf afterwards, for the person to correct the running policy
  /// around it (the paper's Fig. 7).
  nlohmann::json demonstration_task_parameters = nlohmann::json::object();
};

/// Robot options the runner may change (the task gives the rest).
struct RobotConfig {
  /// The controller's attractor-error clip per axis (m; TU Delft controller: 0.05). Experiment
  /// B's attractor-only baseline ("unbounded distance") raises it.
  /// Range: [kMinPositionErrorClipM, kMaxPositionErrorClipM].
  double max_position_error_m = 0.05;
  /// The Gaz et al. joint friction of the real arm (docs/reference/panda.md) in the simulated
  /// plant.
  bool joint_friction = false;
  /// The robot's reflexes (`franka`: a broken Panda limit ends the roll-out as a failure).
  control::ReflexMode reflexes = control::ReflexMode::kFranka;
  /// The collision reflex's upper thresholds (`robot.collision_thresholds: {joint_torque_nm:
  /// [7], cartesian_wrench: [6]}`, each in (0, 10000]); default 50 everywhere, as the authors
  /// configure their Panda for contact tasks (control/reflexes.hpp).
  control::CollisionThresholds collision_thresholds;
};

struct InteractionConfig {
  /// Most rounds of correction; a round is one roll-out from the task's start in which the
  /// teacher may correct. The phase ends early after a successful round without correction
  /// (goal labels aside). Range: [0, kMaxCorrectionRounds].
  int max_correction_rounds = 3;
  /// Simulated length of one round (s). Range: [kMinPhaseDurationS, kMaxPhaseDurationS].
  double duration_s = 10.0;
};

struct EvaluationConfig {
  /// Roll-outs without feedback after the interaction, each from the task's start.
  /// Range: [1, kMaxRollouts].
  int rollouts = 1;
  /// Simulated length of one roll-out (s). Range: [kMinPhaseDurationS, kMaxPhaseDurationS].
  double duration_s = 10.0;
  /// Task parameters changed for the evaluation only (a patch over task.parameters), e.g.
  /// experiment B teaches the full push and evaluates with the box removed. When given, the
  /// evaluation runs on a fresh robot and scene built from the patched parameters.
  nlohmann::json task_parameters = nlohmann::json::object();
  /// The paper's random pushes (A′); seeded per run and roll-out.
  bool disturbance = false;
  control::RandomForceDisturbance::Options disturbance_options;
  /// The stabiliser the evaluation executes ("variance-gradient", "none"; empty: the learner's).
  /// The stabilising prior is an execution component: A′ evaluates one taught policy with it
  /// on and off.
  std::string stabilizer;
};

struct RunConfig {
  std::string task = "unplug";
  nlohmann::json task_parameters = nlohmann::json::object();
  TeacherConfig teacher;
  std::string learner_preset = "default";
  learners::LearnerConfig learner;
  RobotConfig robot;
  InteractionConfig interaction;
  EvaluationConfig evaluation;

  /// Every resolved field (learner: every LearnerConfig field), as results record it.
  nlohmann::json to_json() const;
};

/// The task parameters of each phase: the demonstrations' scene (task.parameters patched by
/// teacher.demonstration_task_parameters), the interaction's (task.parameters) and the
/// evaluation's (patched by evaluation.task_parameters).
nlohmann::json demonstration_task_parameters(const RunConfig& config);
nlohmann::json evaluation_task_parameters(const RunConfig& config);

/// Parses the run part (keys task, teacher, learner, robot, interaction, evaluation); `path`
/// prefixes every error's field path.
RunConfig parse_run_config(const nlohmann::json& run_part, const std::string& path = "");

struct Variant {
  std::string name;
  nlohmann::json patch = nlohmann::json::object();  ///< merge patch over the run part
};

struct SweepAxis {
  std::string path;  ///< dotted path into the run part, e.g. learner.stabilizer; or a factor name
  /// The values set at `path`; for named levels, the merge patch of each level.
  std::vector<nlohmann::json> values;
  /// Named levels (in the order written): values[i] is the patch of level_names[i].
  std::vector<std::string> level_names;

  bool named() const { return !level_names.empty(); }
  /// What the sweep point records for value i: the value, or the level's name.
  nlohmann::json point_value(std::size_t i) const;
  /// Sets value i in a run part (at the path, or as a merge patch).
  void apply(nlohmann::json& run_part, std::size_t i) const;
};

struct ExperimentDefinition {
  std::string name;
  std::string description;
  std::string source;                                  ///< file it came from (for messages)
  nlohmann::json run_part = nlohmann::json::object();  ///< task … evaluation, as written
  std::vector<Variant> variants;                       ///< sorted by name; {"default", {}} if none
  std::vector<SweepAxis> sweep;                        ///< sorted by path
  std::vector<SkipRule> skip;                          ///< combinations not run
  std::vector<std::uint64_t> seeds{1};
  bool quick = false;  ///< the quick patch was applied
  /// The document after the quick patch (what the results record).
  nlohmann::json document;
};

/// Parses and validates a whole experiment document: the base, every variant and every sweep
/// point are parsed as RunConfigs, so a bad value fails here, before anything runs.
ExperimentDefinition parse_experiment(const nlohmann::json& document, const std::string& source,
                                      bool quick = false);
ExperimentDefinition read_experiment(const std::string& path, bool quick = false);

/// Sets `value` at the dotted `path` inside `object` (creating mappings on the way).
void set_at_path(nlohmann::json& object, const std::string& path, const nlohmann::json& value);

}  // namespace ilosa::experiments
