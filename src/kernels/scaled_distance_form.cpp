#include "kernels/scaled_distance_form.hpp"

namespace ilosa::kernels {
namespace {

bool has_profile(const ScaledDistanceForm& part) { return part.profile != nullptr; }
bool has_scale(const ScaledDistanceForm& part) { return part.scale_index >= 0; }
bool has_noise(const ScaledDistanceForm& part) { return part.noise_index >= 0; }

bool is_scale_alone(const ScaledDistanceForm& part) {
  return has_scale(part) && !has_profile(part) && !has_noise(part);
}
bool is_profile_alone(const ScaledDistanceForm& part) {
  return has_profile(part) && !has_scale(part) && !has_noise(part);
}
bool is_noise_alone(const ScaledDistanceForm& part) {
  return has_noise(part) && !has_profile(part) && !has_scale(part);
}

/// `part`'s positions counted from `offset` on instead of from 0.
ScaledDistanceForm shifted(ScaledDistanceForm part, int offset) {
  part.length_scale_index += offset;
  if (has_scale(part)) part.scale_index += offset;
  if (has_noise(part)) part.noise_index += offset;
  return part;
}

/// The part with `profile`'s f and ℓ, `scale`'s c and `noise`'s σ² (each may be absent).
ScaledDistanceForm merged(const ScaledDistanceForm& profile, const ScaledDistanceForm& scale,
                          const ScaledDistanceForm& noise) {
  ScaledDistanceForm whole = profile;
  whole.scale_index = scale.scale_index;
  whole.scale = scale.scale;
  whole.noise_index = noise.noise_index;
  whole.noise = noise.noise;
  return whole;
}

}  // namespace

bool combine_scaled_distance_product(const ScaledDistanceForm& left, ScaledDistanceForm right,
                                     int left_parameters, ScaledDistanceForm& product) {
  right = shifted(right, left_parameters);
  if (is_scale_alone(left) && is_profile_alone(right)) {
    product = merged(right, left, right);
    return true;
  }
  if (is_profile_alone(left) && is_scale_alone(right)) {
    product = merged(left, right, left);
    return true;
  }
  return false;
}

bool combine_scaled_distance_sum(const ScaledDistanceForm& left, ScaledDistanceForm right,
                                 int left_parameters, ScaledDistanceForm& sum) {
  right = shifted(right, left_parameters);
  // The scaled profile: a profile, maybe with its scale, and no noise of its own.
  const auto is_scaled_profile = [](const ScaledDistanceForm& part) {
    return has_profile(part) && !has_noise(part);
  };
  if (is_scaled_profile(left) && is_noise_alone(right)) {
    sum = merged(left, left, right);
    return true;
  }
  if (is_noise_alone(left) && is_scaled_profile(right)) {
    sum = merged(right, right, left);
    return true;
  }
  return false;
}

std::optional<ScaledDistanceForm> match_scaled_distance(const Kernel& kernel) {
  ScaledDistanceForm form;
  if (!kernel.describe_scaled_distance(form) || !has_profile(form)) return std::nullopt;
  return form;
}

}  // namespace ilosa::kernels
