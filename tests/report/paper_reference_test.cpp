// The paper's numbers and the findings checks on synthetic summaries (each can hold, fail or
// be missing).
#include <gtest/gtest.h>

#include "report/paper_reference.hpp"

namespace ilosa::report {
namespace {

experiments::Summary summary_with(
    const std::vector<std::tuple<std::string, std::string, double>>& values) {
  experiments::Summary s;
  for (const auto& [group, metric, mean] : values) {
    s.groups[group].metrics[metric] = experiments::MeanStd{mean, 0.0, 3};
    s.groups[group].runs = 3;
  }
  return s;
}

const FindingCheck& finding(const std::vector<FindingCheck>& checks, const std::string& key) {
  for (const auto& c : checks) {
    if (c.experiment == key) return c;
  }
  throw std::runtime_error("no finding for " + key);
}

TEST(PaperReference, ValuesAreInTheMetricsUnits) {
  EXPECT_DOUBLE_EQ(*paper_value("A2", "prior-off", "goal_error_m"), 0.337);
  EXPECT_DOUBLE_EQ(*paper_value("D", "any-group", "correction_rounds"), 2.07);
  EXPECT_FALSE(paper_value("A", "one-demo", "no_such_metric").has_value());
  EXPECT_EQ(metric_display("goal_error_m").scale, 100);
}

TEST(PaperReference, FindingsHoldFailOrAreNotMeasured) {
  std::vector<std::pair<std::string, experiments::Summary>> summaries = {
      {"A2",
       summary_with({{"prior-off", "goal_error_m", 0.30}, {"prior-on", "goal_error_m", 0.03}})},
      {"B",
       summary_with({{"variable-stiffness-contact-loss", "peak_speed_after_contact_loss_mps", 0.4},
                     {"attractor-only-contact-loss", "peak_speed_after_contact_loss_mps", 0.5}})},
      {"C", summary_with({{"free", "loops_wiped", 5}, {"free", "consistency_m", 0.004}})},
      {"A",
       summary_with({{"one-demo", "success_rate", 1.0}, {"one-demo", "data_efficiency", 0.95}})},
  };
  const auto checks = check_findings(summaries);
  EXPECT_TRUE(*finding(checks, "A2").holds);  // 10×
  EXPECT_FALSE(*finding(checks, "B").holds);  // 0.8 > 0.6
  EXPECT_TRUE(*finding(checks, "C").holds);
  EXPECT_TRUE(*finding(checks, "A").holds);
  EXPECT_FALSE(finding(checks, "D").holds.has_value());  // no D summary
  EXPECT_NE(finding(checks, "B").measured.find("ratio 0.8"), std::string::npos);

  summaries[1]
      .second.groups["attractor-only-contact-loss"]
      .metrics["peak_speed_after_contact_loss_mps"]
      .mean = 0;  // the attractor-only runs never lost contact: no ratio, not a pass or fail
  EXPECT_FALSE(finding(check_findings(summaries), "B").holds.has_value());
  summaries[3].second.groups["one-demo"].metrics["data_efficiency"].mean = 0.85;
  EXPECT_FALSE(*finding(check_findings(summaries), "A").holds);
}

}  // namespace
}  // namespace ilosa::report
