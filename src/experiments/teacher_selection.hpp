#pragma once
// Which simulated person teaches a run: a named profile (one, or a list cycled over the seeds),
// or `population` (tasks::sample_user, one user per seed index: experiment D's participants),
// with numeric overrides of the profile's fields from the config.
#include <cstddef>
#include <string>

#include "experiments/experiment_config.hpp"
#include "tasks/teacher_profile.hpp"

namespace ilosa::experiments {

/// The profile name that selects tasks::sample_user.
inline constexpr const char* kPopulationProfile = "population";

/// The profile of the run with seed index `seed_index`; throws InvalidInput naming
/// `path`.profile or `path`.parameters.<field> for an unknown name, field or bad value.
tasks::TeacherProfile teacher_for_run(const TeacherConfig& teacher, std::size_t seed_index,
                                      const std::string& path = "teacher");

}  // namespace ilosa::experiments
