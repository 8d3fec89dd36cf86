#include "tasks/teacher_profile.hpp"

#include <cmath>
#include <sstream>

#include "common/errors.hpp"
#include "tasks/seeded_random.hpp"

namespace ilosa::tasks {
namespace {

TeacherProfile expert() {
  TeacherProfile p;
  p.name = "expert";
  p.reaction_delay_s = 0.15;
  p.input_noise = 0.01;
  p.signal_dependent_noise = 0.03;
  p.dead_band = 0.05;
  p.patience_s = 0.5;
  p.gain_per_m = 5.0;
  p.deviation_tolerance_m = 0.01;
  p.push_input = 1.0;
  p.path_wobble_m = 0.002;
  p.demo_time_scale = 1.0;
  p.hand_stiffness_n_per_m = 400.0;
  p.hand_damping_ns_per_m = 35.0;
  p.max_hand_force_n = 80.0;
  return p;
}

TeacherProfile novice() {
  TeacherProfile p;
  p.name = "novice";
  p.reaction_delay_s = 0.5;
  p.input_noise = 0.03;
  p.signal_dependent_noise = 0.15;
  p.dead_band = 0.15;
  p.patience_s = 2.0;
  p.gain_per_m = 10.0;
  p.deviation_tolerance_m = 0.03;
  p.push_input = 0.6;
  p.path_wobble_m = 0.01;
  p.demo_time_scale = 1.5;
  p.hand_stiffness_n_per_m = 200.0;
  p.hand_damping_ns_per_m = 25.0;
  p.max_hand_force_n = 45.0;
  return p;
}

double lerp(double a, double b, double s) { return a + s * (b - a); }

}  // namespace

void TeacherProfile::validate() const {
  const std::string who = "teacher profile '" + name + "': ";
  auto in = [&](const char* field, double value, double low, double high) {
    require(std::isfinite(value) && value >= low && value <= high, who, field, " must be in [", low,
            ", ", high, "], got ", value);
  };
  in("reaction_delay_s", reaction_delay_s, 0.0, 2.0);
  in("input_noise", input_noise, 0.0, 1.0);
  in("signal_dependent_noise", signal_dependent_noise, 0.0, 1.0);
  in("dead_band", dead_band, 0.0, 0.5);
  in("patience_s", patience_s, 0.0, 30.0);
  in("gain_per_m", gain_per_m, 1e-3, 1000.0);
  in("deviation_tolerance_m", deviation_tolerance_m, 0.0, 0.5);
  in("push_input", push_input, 1e-3, 1.0);
  in("path_wobble_m", path_wobble_m, 0.0, 0.05);
  in("demo_time_scale", demo_time_scale, 1.0, 5.0);
  in("hand_stiffness_n_per_m", hand_stiffness_n_per_m, 1.0, 1e4);
  in("hand_damping_ns_per_m", hand_damping_ns_per_m, 0.0, 1e3);
  in("max_hand_force_n", max_hand_force_n, 1.0, 500.0);
}

TeacherProfileRegistry& teacher_profile_registry() {
  static TeacherProfileRegistry registry("teacher profile", [](TeacherProfileRegistry& r) {
    // The defaults are the average person.
    r.add("average", "the average user", [] { return TeacherProfile{}; });
    r.add("expert", "quick, precise, calibrated to the interface", expert);
    r.add("novice", "slow, noisy, over-correcting", novice);
  });
  return registry;
}

TeacherProfile teacher_profile(const std::string& name) {
  return teacher_profile_registry().make(name);
}

std::vector<std::string> teacher_profile_names() { return teacher_profile_registry().names(); }

TeacherProfile sample_user(int index, std::uint64_t seed) {
  require(index >= 0 && index < 1000, "teacher: user index must be in [0, 1000), got ", index);
  SeededRandom random = SeededRandom::derived(seed, static_cast<std::uint64_t>(index));
  const TeacherProfile e = expert();
  const TeacherProfile n = novice();
  // One skill level per person, and a spread per trait: a quick but noisy hand exists.
  // In logit space, so that every trait stays strictly between the two profiles and no two
  // users share a value (clamping would give many the expert's exact numbers).
  const double skill = random.uniform(-2.0, 2.0);
  auto trait = [&]() { return 1.0 / (1.0 + std::exp(-(skill + 0.6 * random.standard_normal()))); };
  TeacherProfile p;
  p.name = "user-" + std::to_string(index);
  p.reaction_delay_s = lerp(e.reaction_delay_s, n.reaction_delay_s, trait());
  p.input_noise = lerp(e.input_noise, n.input_noise, trait());
  p.dead_band = lerp(e.dead_band, n.dead_band, trait());
  p.patience_s = lerp(e.patience_s, n.patience_s, trait());
  p.gain_per_m = lerp(e.gain_per_m, n.gain_per_m, trait());
  p.deviation_tolerance_m = lerp(e.deviation_tolerance_m, n.deviation_tolerance_m, trait());
  p.push_input = lerp(e.push_input, n.push_input, trait());
  p.path_wobble_m = lerp(e.path_wobble_m, n.path_wobble_m, trait());
  p.demo_time_scale = lerp(e.demo_time_scale, n.demo_time_scale, trait());
  const double strength = trait();
  p.hand_stiffness_n_per_m = lerp(e.hand_stiffness_n_per_m, n.hand_stiffness_n_per_m, strength);
  p.hand_damping_ns_per_m = lerp(e.hand_damping_ns_per_m, n.hand_damping_ns_per_m, strength);
  p.max_hand_force_n = lerp(e.max_hand_force_n, n.max_hand_force_n, strength);
  // Drawn last, so that adding the trait left every earlier trait of each user as it was.
  p.signal_dependent_noise = lerp(e.signal_dependent_noise, n.signal_dependent_noise, trait());
  return p;
}

}  // namespace ilosa::tasks
