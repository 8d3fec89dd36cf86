#pragma once
// The paper's findings checked on this run. Each finding states what must hold for it to be
// measured at all (its precondition: the event it measures happened, the baseline works, the
// variants share the policy, reflex stops are counted), checks that on the runs, and only then
// compares with the paper; a failed precondition reads "not measurable: …", never yes or no.
#include <optional>
#include <string>
#include <vector>

#include "experiments/result_files.hpp"

namespace ilosa::report {

/// One experiment's results as the findings read them.
struct FindingInput {
  std::string key;  ///< "A", "A2", "B", "C", "D"
  experiments::Summary summary;
  std::vector<experiments::RunRecord> runs;
};

struct FindingCheck {
  std::string experiment;
  std::string claim;         ///< "the prior reduces the mean goal error at least 5× (paper: 10×)"
  std::string precondition;  ///< what must hold for the claim to be measured
  std::string measured;      ///< what this run shows, with numbers
  std::optional<bool> holds;   ///< empty when not measured or not measurable
  std::string not_measurable;  ///< which precondition failed, and how (empty if all held)
  /// "yes", "no", "not measurable: …" or "not measured".
  std::string status() const;
};

/// The TCP speed the box must at least have had when it was taken away (m/s): the push was
/// under way, not over.
inline constexpr double kMinBoxSpeedAtContactLossMps = 0.02;

std::vector<FindingCheck> check_findings(const std::vector<FindingInput>& inputs);

/// Reflex stops per group from the runs' `reflex` metric ("no reflex information" when no run
/// records it): "variant-a 0, variant-b 2".
std::string reflex_stops(const std::vector<experiments::RunRecord>& runs);

}  // namespace ilosa::report
