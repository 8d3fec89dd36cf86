#include "experiments/teacher_selection.hpp"

#include <map>

#include "common/errors.hpp"
#include "experiments/json_reader.hpp"

namespace ilosa::experiments {
namespace {

// The numeric fields of TeacherProfile, by the names the config uses.
std::map<std::string, double*> profile_fields(tasks::TeacherProfile& p) {
  return {{"reaction_delay_s", &p.reaction_delay_s},
          {"input_noise", &p.input_noise},
          {"signal_dependent_noise", &p.signal_dependent_noise},
          {"dead_band", &p.dead_band},
          {"patience_s", &p.patience_s},
          {"gain_per_m", &p.gain_per_m},
          {"deviation_tolerance_m", &p.deviation_tolerance_m},
          {"push_input", &p.push_input},
          {"path_wobble_m", &p.path_wobble_m},
          {"demo_time_scale", &p.demo_time_scale},
          {"hand_stiffness_n_per_m", &p.hand_stiffness_n_per_m},
          {"hand_damping_ns_per_m", &p.hand_damping_ns_per_m},
          {"max_hand_force_n", &p.max_hand_force_n}};
}

}  // namespace

tasks::TeacherProfile teacher_for_run(const TeacherConfig& teacher, std::size_t seed_index,
                                      const std::string& path) {
  const std::string& name = teacher.profiles[seed_index % teacher.profiles.size()];
  tasks::TeacherProfile profile;
  try {
    profile = name == kPopulationProfile
                  ? tasks::sample_user(static_cast<int>(seed_index % 1000), teacher.population_seed)
                  : tasks::teacher_profile(name);
  } catch (const InvalidInput& e) {
    throw InvalidInput(join_path(path, "profile") + ": " + e.what() + " (or '" +
                       kPopulationProfile + "')");
  }
  auto fields = profile_fields(profile);
  for (auto it = teacher.parameters.begin(); it != teacher.parameters.end(); ++it) {
    const auto field = fields.find(it.key());
    if (field == fields.end()) {
      std::string known;
      for (const auto& f : fields) known += (known.empty() ? "" : ", ") + f.first;
      throw InvalidInput(join_path(path, "parameters." + it.key()) +
                         ": unknown teacher profile field; known: " + known);
    }
    *field->second = it->get<double>();
  }
  try {
    profile.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(join_path(path, "parameters") + ": " + e.what());
  }
  return profile;
}

}  // namespace ilosa::experiments
