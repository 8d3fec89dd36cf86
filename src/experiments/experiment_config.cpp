#include "experiments/experiment_config.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "experiments/json_reader.hpp"
#include "experiments/teacher_selection.hpp"
#include "experiments/yaml_json.hpp"
#include "learners/config_field_error.hpp"
#include "learners/config_io.hpp"
#include "learners/stabilizer.hpp"
#include "tasks/task_registry.hpp"

namespace ilosa::experiments {
namespace {

/// Names that become folders of the results (the experiment, its variants) may use letters,
/// digits, '-', '_' and '.', not start with '.', so that none escapes the output folder.
bool is_folder_name(const std::string& name) {
  return !name.empty() && name.size() <= 100 && name.front() != '.' &&
         std::all_of(name.begin(), name.end(), [](char ch) {
           return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ||
                  ch == '.';
         });
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// A mapping of numbers (task parameters and their patches); {} when absent.
nlohmann::json numeric_mapping(JsonReader& r, const std::string& key) {
  const auto& mapping = r.raw(key);
  if (mapping.is_null()) return nlohmann::json::object();
  if (!mapping.is_object()) fail_field(r.field_path(key), "must be a mapping", mapping);
  for (auto it = mapping.begin(); it != mapping.end(); ++it)
    if (!it->is_number())
      fail_field(join_path(r.field_path(key), it.key()), "must be a number", *it);
  return mapping;
}

// A list of `n` thresholds in (0, 10000] (robot.collision_thresholds.*); the fallback if absent.
template <int N>
Eigen::Matrix<double, N, 1> threshold_list(const nlohmann::json& list, const std::string& path,
                                           const Eigen::Matrix<double, N, 1>& fallback) {
  if (list.is_null()) return fallback;
  if (!list.is_array() || list.size() != static_cast<std::size_t>(N))
    fail_field(path, "must be a list of " + std::to_string(N) + " numbers", list);
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    const auto& v = list[static_cast<std::size_t>(i)];
    if (!v.is_number() || !(v.get<double>() > 0.0) || v.get<double>() > 1e4)
      fail_field(path + "[" + std::to_string(i) + "]", "must be a number in (0, 10000]", v);
    out[i] = v.get<double>();
  }
  return out;
}

control::CollisionThresholds parse_collision_thresholds(const nlohmann::json& raw,
                                                        const std::string& path,
                                                        control::CollisionThresholds fallback) {
  JsonReader r(raw, path);
  fallback.joint_torque_nm = threshold_list<7>(
      r.raw("joint_torque_nm"), r.field_path("joint_torque_nm"), fallback.joint_torque_nm);
  fallback.cartesian_wrench = threshold_list<6>(
      r.raw("cartesian_wrench"), r.field_path("cartesian_wrench"), fallback.cartesian_wrench);
  r.finish();
  return fallback;
}

learners::LearnerConfig parse_learner(const nlohmann::json& section, const std::string& path,
                                      std::string& preset) {
  JsonReader reader(section, path);
  preset = reader.string("preset", "default");
  learners::LearnerConfig base;
  try {
    base = learners::learner_preset(preset);
  } catch (const InvalidInput& e) {
    throw InvalidInput(join_path(path, "preset") + ": " + e.what());
  }
  nlohmann::json fields = section.is_null() ? nlohmann::json::object() : section;
  fields.erase("preset");
  try {
    return learners::config_from_json(fields, base);
  } catch (const learners::InvalidField& e) {
    throw InvalidInput(join_path(path, e.field()) + ": " + e.rule());
  } catch (const InvalidInput& e) {
    throw InvalidInput(path + ": " + e.what());
  }
}

control::RandomForceDisturbance::Options parse_disturbance(const nlohmann::json& section,
                                                           const std::string& path) {
  JsonReader r(section, path);
  control::RandomForceDisturbance::Options o;
  o.mean_n = r.number_in("mean_n", o.mean_n, -kInf, kInf);
  o.stddev_n = r.number_in("stddev_n", o.stddev_n, 0, kInf);
  o.period_s = r.positive("period_s", o.period_s);
  o.hold_s = r.positive("hold_s", o.period_s);
  if (o.hold_s > o.period_s) fail_field(r.field_path("hold_s"), "must be <= period_s", o.hold_s);
  o.random_sign = r.boolean("random_sign", o.random_sign);
  const auto& axes = r.raw("axes");
  if (!axes.is_null()) {
    const bool ok =
        axes.is_array() && axes.size() == 3 &&
        std::all_of(axes.begin(), axes.end(), [](const auto& a) {
          return a.is_number() && (a.template get<double>() == 0 || a.template get<double>() == 1);
        });
    if (!ok) fail_field(r.field_path("axes"), "must be a list of three 0/1 values", axes);
    o.axes = Eigen::Vector3d(axes[0].get<double>(), axes[1].get<double>(), axes[2].get<double>());
  }
  o.start_s = r.number_in("start_s", o.start_s, 0, kInf);
  o.end_s = r.number("end_s", o.end_s);
  if (!(o.end_s > o.start_s)) fail_field(r.field_path("end_s"), "must be > start_s", o.end_s);
  r.finish();
  return o;
}

// Builds the task in one phase's scene (the run's parameters patched by the phase's), so that a
// bad name or parameter fails when the config is read, under the field path that gave it.
void require_task_scene(const std::string& task, const nlohmann::json& parameters,
                        const std::string& path) {
  tasks::ParameterMap map;
  for (auto it = parameters.begin(); it != parameters.end(); ++it)
    map[it.key()] = it->get<double>();
  try {
    tasks::make_task(task, map);
  } catch (const InvalidInput& e) {
    throw InvalidInput(path + ": " + e.what());
  }
}

// RFC 7386 merge patch: objects merge key by key, null deletes, anything else replaces.
nlohmann::json merged(nlohmann::json target, const nlohmann::json& patch) {
  target.merge_patch(patch);
  return target;
}

}  // namespace

void set_at_path(nlohmann::json& object, const std::string& path, const nlohmann::json& value) {
  nlohmann::json* node = &object;
  std::size_t begin = 0;
  while (true) {
    const auto dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot - begin);
    require(!key.empty(), "sweep: '", path, "' is not a dotted path of keys");
    if (node->is_null()) *node = nlohmann::json::object();
    require(node->is_object(), "sweep: '", path, "' goes through a value that is not a mapping");
    if (dot == std::string::npos) {
      (*node)[key] = value;
      return;
    }
    node = &(*node)[key];
    begin = dot + 1;
  }
}

nlohmann::json SweepAxis::point_value(std::size_t i) const {
  return named() ? nlohmann::json(level_names.at(i)) : values.at(i);
}

void SweepAxis::apply(nlohmann::json& run_part, std::size_t i) const {
  if (named())
    run_part.merge_patch(values.at(i));
  else
    set_at_path(run_part, path, values.at(i));
}

nlohmann::json RunConfig::to_json() const {
  nlohmann::json d = nlohmann::json::object();
  const auto& o = evaluation.disturbance_options;
  d["task"] = {{"name", task}, {"parameters", task_parameters}};
  d["teacher"] = {{"profile", teacher.profiles},
                  {"demonstrations", teacher.demonstrations},
                  {"parameters", teacher.parameters},
                  {"population_seed", teacher.population_seed},
                  {"demonstration_task_parameters", teacher.demonstration_task_parameters}};
  d["robot"] = {{"max_position_error_m", robot.max_position_error_m},
                {"joint_friction", robot.joint_friction},
                {"reflexes", control::reflex_mode_name(robot.reflexes)},
                {"collision_thresholds",
                 {{"joint_torque_nm",
                   std::vector<double>(robot.collision_thresholds.joint_torque_nm.data(),
                                       robot.collision_thresholds.joint_torque_nm.data() + 7)},
                  {"cartesian_wrench",
                   std::vector<double>(robot.collision_thresholds.cartesian_wrench.data(),
                                       robot.collision_thresholds.cartesian_wrench.data() + 6)}}}};
  d["learner"] = learners::config_to_json(learner);
  d["learner"]["preset"] = learner_preset;
  d["interaction"] = {{"max_correction_rounds", interaction.max_correction_rounds},
                      {"duration_s", interaction.duration_s}};
  d["evaluation"] = {{"rollouts", evaluation.rollouts},
                     {"duration_s", evaluation.duration_s},
                     {"task_parameters", evaluation.task_parameters}};
  if (!evaluation.stabilizer.empty()) d["evaluation"]["stabilizer"] = evaluation.stabilizer;
  if (evaluation.disturbance) {
    d["evaluation"]["disturbance"] = {
        {"mean_n", o.mean_n},           {"stddev_n", o.stddev_n},
        {"period_s", o.period_s},       {"hold_s", o.hold_s},
        {"random_sign", o.random_sign}, {"axes", {o.axes.x(), o.axes.y(), o.axes.z()}},
        {"start_s", o.start_s}};
    if (std::isfinite(o.end_s)) d["evaluation"]["disturbance"]["end_s"] = o.end_s;
  } else {
    d["evaluation"]["disturbance"] = nullptr;
  }
  return d;
}

nlohmann::json demonstration_task_parameters(const RunConfig& config) {
  nlohmann::json parameters = config.task_parameters;
  parameters.merge_patch(config.teacher.demonstration_task_parameters);
  return parameters;
}

nlohmann::json evaluation_task_parameters(const RunConfig& config) {
  nlohmann::json parameters = config.task_parameters;
  parameters.merge_patch(config.evaluation.task_parameters);
  return parameters;
}

namespace {

void parse_task_section(JsonReader& root, RunConfig& c) {
  const auto& section = root.raw("task");
  if (section.is_null()) fail_field(root.field_path("task"), "is required", section);
  JsonReader r(section, root.field_path("task"));
  const auto& name = r.raw("name");
  if (!name.is_string() || name.get<std::string>().empty())
    fail_field(r.field_path("name"), "must be a task name", name);
  c.task = name.get<std::string>();
  c.task_parameters = numeric_mapping(r, "parameters");
  r.finish();
}

void parse_teacher_section(JsonReader& root, RunConfig& c) {
  JsonReader r(root.raw("teacher"), root.field_path("teacher"));
  c.teacher.profiles = r.strings("profile", c.teacher.profiles);
  c.teacher.demonstrations = static_cast<int>(
      r.integer_at_least("demonstrations", c.teacher.demonstrations, 1, kMaxDemonstrations));
  c.teacher.parameters = numeric_mapping(r, "parameters");
  c.teacher.population_seed = r.seed("population_seed", c.teacher.population_seed);
  c.teacher.demonstration_task_parameters = numeric_mapping(r, "demonstration_task_parameters");
  r.finish();
}

void parse_robot_section(JsonReader& root, RunConfig& c) {
  JsonReader r(root.raw("robot"), root.field_path("robot"));
  c.robot.max_position_error_m = r.number_in("max_position_error_m", c.robot.max_position_error_m,
                                             kMinPositionErrorClipM, kMaxPositionErrorClipM);
  c.robot.joint_friction = r.boolean("joint_friction", c.robot.joint_friction);
  c.robot.reflexes = control::parse_reflex_mode(
      r.string("reflexes", control::reflex_mode_name(c.robot.reflexes)), r.field_path("reflexes"));
  c.robot.collision_thresholds = parse_collision_thresholds(r.raw("collision_thresholds"),
                                                            r.field_path("collision_thresholds"),
                                                            c.robot.collision_thresholds);
  r.finish();
}

void parse_interaction_section(JsonReader& root, RunConfig& c) {
  JsonReader r(root.raw("interaction"), root.field_path("interaction"));
  c.interaction.max_correction_rounds = static_cast<int>(r.integer_at_least(
      "max_correction_rounds", c.interaction.max_correction_rounds, 0, kMaxCorrectionRounds));
  c.interaction.duration_s =
      r.number_in("duration_s", c.interaction.duration_s, kMinPhaseDurationS, kMaxPhaseDurationS);
  r.finish();
}

void parse_evaluation_section(JsonReader& root, RunConfig& c) {
  JsonReader r(root.raw("evaluation"), root.field_path("evaluation"));
  c.evaluation.rollouts =
      static_cast<int>(r.integer_at_least("rollouts", c.evaluation.rollouts, 1, kMaxRollouts));
  c.evaluation.duration_s =
      r.number_in("duration_s", c.evaluation.duration_s, kMinPhaseDurationS, kMaxPhaseDurationS);
  c.evaluation.task_parameters = numeric_mapping(r, "task_parameters");
  const auto& stabilizer = r.raw("stabilizer");
  if (!stabilizer.is_null()) {
    if (!stabilizer.is_string())
      fail_field(r.field_path("stabilizer"), "must be a stabiliser name", stabilizer);
    learners::stabilizer_registry().require_known(stabilizer.get<std::string>(),
                                                  r.field_path("stabilizer"));
    c.evaluation.stabilizer = stabilizer.get<std::string>();
  }
  const auto& disturbance = r.raw("disturbance");
  c.evaluation.disturbance = !disturbance.is_null();
  if (c.evaluation.disturbance)
    c.evaluation.disturbance_options = parse_disturbance(disturbance, r.field_path("disturbance"));
  r.finish();
}

// The task validates its parameters in each phase's scene (its messages name the key), and each
// teacher profile is built, so that a bad run fails when the config is read.
void require_buildable(const RunConfig& c, const JsonReader& root) {
  require_task_scene(c.task, c.task_parameters, root.field_path("task"));
  require_task_scene(c.task, evaluation_task_parameters(c),
                     root.field_path("evaluation.task_parameters"));
  require_task_scene(c.task, demonstration_task_parameters(c),
                     root.field_path("teacher.demonstration_task_parameters"));
  for (std::size_t k = 0; k < c.teacher.profiles.size(); ++k)
    teacher_for_run(c.teacher, k, root.field_path("teacher"));
}

}  // namespace

RunConfig parse_run_config(const nlohmann::json& run_part, const std::string& path) {
  JsonReader root(run_part, path);
  RunConfig c;
  parse_task_section(root, c);
  parse_teacher_section(root, c);
  parse_robot_section(root, c);
  c.learner = parse_learner(root.raw("learner"), root.field_path("learner"), c.learner_preset);
  parse_interaction_section(root, c);
  parse_evaluation_section(root, c);
  root.finish();
  require_buildable(c, root);
  return c;
}

namespace {

// seeds: a list, or {first, count}; no seed twice.
void parse_seeds(JsonReader& top, ExperimentDefinition& e) {
  const auto& seeds = top.raw("seeds");
  if (seeds.is_array()) {
    e.seeds.clear();
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (!seeds[i].is_number_unsigned())
        fail_field("seeds[" + std::to_string(i) + "]", "must be a non-negative integer", seeds[i]);
      e.seeds.push_back(seeds[i].get<std::uint64_t>());
    }
    if (e.seeds.empty()) fail_field("seeds", "must not be empty", seeds);
    if (e.seeds.size() > static_cast<std::size_t>(kMaxSeeds))
      fail_field("seeds", "must list at most " + std::to_string(kMaxSeeds) + " seeds",
                 seeds.size());
  } else if (!seeds.is_null()) {
    JsonReader r(seeds, "seeds");
    const std::uint64_t first = r.seed("first", 1);
    const auto count = r.integer_at_least("count", 1, 1, kMaxSeeds);
    r.finish();
    e.seeds.clear();
    for (long long i = 0; i < count; ++i) e.seeds.push_back(first + static_cast<std::uint64_t>(i));
  }
  auto sorted = e.seeds;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    fail_field("seeds", "must not repeat a seed", seeds);
}

// variants: name -> patch of the run, each checked as a run; one "default" when absent.
void parse_variants(JsonReader& top, ExperimentDefinition& e) {
  const auto& variants = top.raw("variants");
  if (!variants.is_null()) {
    if (!variants.is_object() || variants.empty())
      fail_field("variants", "must be a non-empty mapping of name to patch", variants);
    for (auto it = variants.begin(); it != variants.end(); ++it) {
      const std::string path = "variants." + it.key();
      if (!is_folder_name(it.key()))
        fail_field(path, "a variant name may use letters, digits, - _ .", it.key());
      const nlohmann::json patch = it->is_null() ? nlohmann::json::object() : *it;
      if (!patch.is_object()) fail_field(path, "must be a mapping (a patch of the run)", *it);
      parse_run_config(merged(e.run_part, patch), path);
      e.variants.push_back({it.key(), patch});
    }
  } else {
    e.variants.push_back({"default", nlohmann::json::object()});
  }
}

// sweep: dotted path -> list of values, or level name -> patch; every point checked as a run
// with every variant.
void parse_sweep(JsonReader& top, ExperimentDefinition& e) {
  const auto& sweep = top.raw("sweep");
  if (!sweep.is_null()) {
    if (!sweep.is_object()) fail_field("sweep", "must be a mapping of dotted path to list", sweep);
    for (auto it = sweep.begin(); it != sweep.end(); ++it) {
      const std::string path = "sweep." + it.key();
      const bool named = it->is_object();
      if (!(it->is_array() || named) || it->empty())
        fail_field(path, "must be a non-empty list, or a mapping of level name to patch", *it);
      SweepAxis axis{it.key(), {}, {}};
      for (auto level = it->begin(); level != it->end(); ++level) {
        if (named) {
          if (!level->is_object())
            fail_field(path + "." + level.key(), "must be a mapping (a patch of the run)", *level);
          axis.level_names.push_back(level.key());
        }
        axis.values.push_back(*level);
      }
      for (std::size_t i = 0; i < axis.values.size(); ++i) {
        const std::string value_path =
            named ? path + "." + axis.level_names[i] : path + "[" + std::to_string(i) + "]";
        // Each value must give a valid run with every variant.
        for (const auto& v : e.variants) {
          nlohmann::json run = merged(e.run_part, v.patch);
          try {
            axis.apply(run, i);
          } catch (const InvalidInput& ex) {
            throw InvalidInput(path + ": " + ex.what());
          }
          parse_run_config(run, value_path);
        }
      }
      e.sweep.push_back(std::move(axis));
    }
  }
}

}  // namespace

ExperimentDefinition parse_experiment(const nlohmann::json& original, const std::string& source,
                                      bool quick) {
  require(original.is_object(), source, ": an experiment must be a mapping, got ",
          JsonText(original));
  nlohmann::json document = original;
  if (quick) {
    const auto it = original.find("quick");
    if (it != original.end() && !it->is_null()) {
      if (!it->is_object()) fail_field("quick", "must be a mapping (a patch of this file)", *it);
      nlohmann::json patch = *it;
      patch.erase("quick");
      document.merge_patch(patch);
    }
  }
  ExperimentDefinition e;
  e.source = source;
  e.quick = quick;
  e.document = document;
  JsonReader top(document, "");
  e.name = top.string("name", "");
  if (e.name.empty()) fail_field("name", "is required", nullptr);
  // The name is the experiment's folder under --out: no separators, no "..".
  if (!is_folder_name(e.name))
    fail_field("name", "may use letters, digits, - _ . (not first: .), as a folder name", e.name);
  e.description = top.has("description") ? top.string("description", "") : "";
  top.raw("quick");
  for (const char* key : {"task", "teacher", "learner", "robot", "interaction", "evaluation"}) {
    const auto& section = top.raw(key);
    if (!section.is_null()) e.run_part[key] = section;
  }
  const RunConfig base = parse_run_config(e.run_part, "");

  parse_seeds(top, e);
  parse_variants(top, e);
  parse_sweep(top, e);
  std::map<std::string, std::vector<nlohmann::json>> axes;
  for (const auto& v : e.variants) axes["variant"].push_back(v.name);
  for (const auto& axis : e.sweep)
    for (std::size_t i = 0; i < axis.values.size(); ++i)
      axes[axis.path].push_back(axis.point_value(i));
  e.skip = parse_skip_rules(top.raw("skip"), axes);
  // Read by the atlas report (report layer); here it only has to be a mapping.
  const auto& atlas = top.raw("atlas");
  if (!atlas.is_null() && !atlas.is_object()) fail_field("atlas", "must be a mapping", atlas);
  (void)base;
  top.finish();
  std::size_t planned = e.variants.size() * e.seeds.size();
  for (const auto& axis : e.sweep) {
    planned *= axis.values.size();
    if (planned > kMaxPlannedRuns) break;  // stop before the product itself can overflow
  }
  require(planned <= kMaxPlannedRuns, source, ": variants x sweep points x seeds plan more than ",
          kMaxPlannedRuns, " runs");
  return e;
}

ExperimentDefinition read_experiment(const std::string& path, bool quick) {
  return parse_experiment(read_yaml_file(path), path, quick);
}

}  // namespace ilosa::experiments
