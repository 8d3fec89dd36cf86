#pragma once
// The runs of an experiment, in one deterministic order: variants by name, then the sweep's
// points (the product of the axes, the last axis fastest), then the seeds as listed. Each run has
// a stable id, `<group>/seed-<seed>`, which is also its directory under the output directory;
// the group is the variant, followed by `+<key>=<value>` per sweep axis.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/experiment_config.hpp"

namespace ilosa::experiments {

struct PlannedRun {
  std::size_t index = 0;  ///< position in the full plan
  std::string group;      ///< variant and sweep point: what summary.json aggregates over
  std::string variant;
  nlohmann::json sweep_point = nlohmann::json::object();  ///< dotted path → value
  std::uint64_t seed = 1;
  std::size_t seed_index = 0;  ///< position of the seed in the list (picks the teacher profile)
  RunConfig config;
  /// group + "/seed-" + seed: the run's directory relative to the output directory.
  std::string id() const;
};

/// A variant and sweep point that a skip rule of the config removed from the plan.
struct SkippedGroup {
  std::string group;
  std::string variant;
  nlohmann::json sweep_point = nlohmann::json::object();
  std::string reason;  ///< the rule's
};

/// The runs, without the points a skip rule removes (those go to `skipped` if given).
std::vector<PlannedRun> plan_runs(const ExperimentDefinition& experiment,
                                  std::vector<SkippedGroup>* skipped = nullptr);

/// `I/N` with 0 <= I < N: the I-th of N slices (run k belongs to slice k mod N).
struct Shard {
  int index = 0;
  int count = 1;
};
/// Parses "I/N"; errors name `field` and the text.
Shard parse_shard(const std::string& text, const std::string& field = "--shard");
std::vector<PlannedRun> select_shard(const std::vector<PlannedRun>& runs, const Shard& shard);

/// A file-system-safe rendering of a sweep value (letters, digits, `-`, `_`, `.` kept).
std::string label_of(const nlohmann::json& value);

}  // namespace ilosa::experiments
