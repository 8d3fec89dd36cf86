#pragma once
// What the paper reports (Franzese et al., IROS 2021, Sec. V, Tables I–V; the numbers as
// collected in docs/reference/ilosa-algorithm.md §10) and the findings the simulation is meant
// to reproduce, in the units of the experiments' metrics (s, m, fractions).
#include <optional>
#include <string>
#include <vector>

#include "experiments/result_files.hpp"

namespace ilosa::report {

/// One number of the paper: experiment key, the variant (group) of our config it corresponds
/// to ("" for every group) and the metric.
struct PaperValue {
  std::string experiment;
  std::string group;
  std::string metric;
  double value = 0;
};
const std::vector<PaperValue>& paper_values();
/// The paper's value for (experiment, group, metric), if it reports one.
std::optional<double> paper_value(const std::string& experiment, const std::string& group,
                                  const std::string& metric);

/// How a metric is shown: "goal_error_m" → "goal error [cm]" with the factor 100.
struct MetricDisplay {
  std::string label;
  double scale = 1;
};
MetricDisplay metric_display(const std::string& metric);
/// The metrics each experiment's table shows, in order (others are listed after them).
const std::vector<std::string>& table_metrics(const std::string& experiment);

}  // namespace ilosa::report
