#pragma once
// Learner models on disk: one versioned JSON document
//
//   { "format": "ilosa-learner-model", "version": 2,
//     "config": { <every LearnerConfig field> },
//     "attractor_kernel": "<spec>", "theta": [log θ …],
//     "database": { "positions": [[x,y,z]…], "attractor_targets": […], "stiffness_targets": […],
//                   "orientations": [[w,x,y,z]…], "gripper": […] },
//     "stabilizer_gain": α,
//     "nullspace": null | { "kernel": "<spec>", "theta": […], "positions": […], "joints": […],
//                           ["inducing_inputs": […]] },
//     ["inducing_inputs": [[x,y,z]…]],     (sparse-vfe and sparse-fitc only)
//     "counters": { "feedback_steps", "modifications", "additions", "goal_labels" } }
//
// Writes go to a temporary file that is renamed over the target. Loading validates everything
// (format, version, every field's type and shape, θ against the spec) and rejects a truncated,
// corrupted or future-version file with an InvalidInput error; the GPs are refitted from the
// databases, so the loaded learner gives the same commands.
//
// Version 2 added config.regressor, config.inducing, config.inducing_selection and the inducing
// inputs of a sparse regressor; a version 1 file has none of them and loads as the exact GP.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "learners/ilosa_learner.hpp"

namespace ilosa::learners {

inline constexpr const char* kModelFormat = "ilosa-learner-model";
inline constexpr int kModelVersion = 2;

nlohmann::json model_to_json(const IlosaLearner& learner);
std::unique_ptr<IlosaLearner> model_from_json(const nlohmann::json& document);

/// SHA-256 (hex) of the policy a learner executes: model_to_json without the execution
/// components (config.stabilizer, stabilizer_gain), so that one taught model run with the
/// stabilising prior on and off has one fingerprint.
std::string policy_sha256(const IlosaLearner& learner);

/// Atomic write of model_to_json.
void save_model(const IlosaLearner& learner, const std::string& path);
/// Reads and validates; errors name `path`.
std::unique_ptr<IlosaLearner> load_model(const std::string& path);

}  // namespace ilosa::learners
