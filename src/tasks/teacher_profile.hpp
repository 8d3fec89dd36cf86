#pragma once
// How a simulated person teaches: reaction delay, input noise, dead-band, patience and gain of
// their SpaceNavigator corrections, and the hand they guide the robot with. Named profiles
// (`expert`, `average`, `novice`) and a seeded population of users for experiment D (the paper's
// 15 participants).
#include <cstdint>
#include <string>
#include <vector>

#include "common/registry.hpp"

namespace ilosa::tasks {

struct TeacherProfile {
  std::string name = "average";
  // Teleoperation (ScriptedTeacher::feedback).
  /// Time from seeing the robot to moving the input device (s); human visuo-motor reaction.
  double reaction_delay_s = 0.3;
  /// Input noise per axis while the person acts (in units of u ∈ [−1, 1]), white at the control
  /// rate, of standard deviation sqrt(input_noise² + (signal_dependent_noise · |u|)²) where u is
  /// the intended input: a constant part, and one proportional to the command (the
  /// signal-dependent noise of human motor control, Harris & Wolpert 1998; force CV of a few
  /// per cent, Jones et al. 2002), so a gentle push is not drowned in noise on the other axes.
  double input_noise = 0.02;
  /// Coefficient of the noise proportional to the intended input's norm (see input_noise).
  double signal_dependent_noise = 0.08;
  /// |u_i| below this reads as zero (the device's and the person's dead-band), in units of u.
  double dead_band = 0.1;
  /// How long the robot may stall away from the goal before the person pushes it on (s).
  double patience_s = 1.0;
  /// Input per metre of deviation from the intended path (1/m): a tap u = gain · deviation.
  /// A person calibrated to ILoSA's interface (each 100 Hz tick moves the attractor by u·Δ_lim,
  /// Δ_lim = 4 cm; a tap lasts 50 ms) taps with 1 / (0.05 s · 100 Hz · 0.04 m) = 5/m, so that
  /// the tap moves the robot by the deviation: the expert; more is over-correction.
  double gain_per_m = 7.5;
  /// Deviation from the intended path the person tolerates without correcting (m).
  double deviation_tolerance_m = 0.02;
  /// Input magnitude of a push along the intended direction when the task stalls (0, 1].
  double push_input = 0.8;
  // Kinesthetic demonstration (ScriptedTeacher::demonstrate).
  /// Amplitude of the slow wobble of the person's hand about the intended path (m).
  double path_wobble_m = 0.005;
  /// Demonstration duration over the intent's (≥ 1: a novice moves more slowly).
  double demo_time_scale = 1.2;
  /// Hand-arm impedance and strength of the person guiding the robot (control::TeacherHand).
  double hand_stiffness_n_per_m = 300.0;
  double hand_damping_ns_per_m = 30.0;
  double max_hand_force_n = 60.0;

  /// Throws ilosa::InvalidInput naming the field and value.
  void validate() const;
};

using TeacherProfileRegistry = Registry<TeacherProfile()>;
/// The named profiles (`expert`, `average`, `novice`), open to add() from a user's code.
TeacherProfileRegistry& teacher_profile_registry();

/// A registered profile; throws ilosa::InvalidInput listing them otherwise.
TeacherProfile teacher_profile(const std::string& name);
std::vector<std::string> teacher_profile_names();

/// User `index` (0 ≤ index < 1000) of a seeded population: each field drawn between the
/// expert's and the novice's value (a shared skill level plus per-field spread), so that
/// indices 0..14 give 15 distinct simulated participants; named "user-<index>".
TeacherProfile sample_user(int index, std::uint64_t seed);

}  // namespace ilosa::tasks
