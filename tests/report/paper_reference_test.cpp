// The paper's numbers and the findings checks on synthetic summaries (each can hold, fail or
// be missing).
#include <gtest/gtest.h>

#include "report/findings.hpp"
#include "report/paper_reference.hpp"

namespace ilosa::report {
namespace {

experiments::Summary summary_with(
    const std::vector<std::tuple<std::string, std::string, double>>& values) {
  experiments::Summary s;
  for (const auto& [group, metric, mean] : values) {
    s.groups[group].metrics[metric] = experiments::MeanStd{mean, 0.0, 3, mean, mean, mean};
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

experiments::RunRecord run(const std::string& group, std::uint64_t seed,
                           std::map<std::string, double> metrics, const std::string& sha = "") {
  experiments::RunRecord r;
  r.group = r.variant = group;
  r.seed = seed;
  r.id = group + "/seed-" + std::to_string(seed);
  r.metrics = std::move(metrics);
  if (!sha.empty()) r.text_metrics["policy_sha256"] = sha;
  return r;
}

std::vector<FindingInput> passing_inputs() {
  const std::string vs = "variable-stiffness-contact-loss", ao = "attractor-only-contact-loss";
  return {
      {"A2",
       summary_with({{"prior-off", "goal_error_m", 0.30}, {"prior-on", "goal_error_m", 0.03}}),
       {run("prior-on", 1, {}, "abc"), run("prior-off", 1, {}, "abc")}},
      {"B",
       summary_with({{vs, "peak_speed_after_contact_loss_mps", 0.4},
                     {ao, "peak_speed_after_contact_loss_mps", 0.8},
                     {"attractor-only", "success_rate", 1.0}}),
       {run(vs, 1, {{"box_speed_at_contact_loss_mps", 0.2}}),
        run(ao, 1, {{"box_speed_at_contact_loss_mps", 0.3}})}},
      {"C",
       summary_with({{"free", "loops_wiped", 5}, {"free", "consistency_m", 0.004}}),
       {run("free", 1, {{"consistency_loops", 5}})}},
      {"A",
       summary_with({{"one-demo", "success_rate", 1.0}, {"one-demo", "data_efficiency", 0.95}}),
       {}},
  };
}

const FindingCheck& b_finding(const std::vector<FindingCheck>& checks) {
  return finding(checks, "B");
}

TEST(PaperReference, FindingsHoldFailOrAreNotMeasured) {
  auto inputs = passing_inputs();
  const auto checks = check_findings(inputs);
  EXPECT_TRUE(*finding(checks, "A2").holds) << finding(checks, "A2").status();  // 10×
  EXPECT_TRUE(*b_finding(checks).holds) << b_finding(checks).status();          // 0.5 ≤ 0.6
  EXPECT_TRUE(*finding(checks, "C").holds);
  EXPECT_TRUE(*finding(checks, "A").holds);
  EXPECT_FALSE(finding(checks, "D").holds.has_value());  // no D results
  EXPECT_EQ(finding(checks, "D").status(), "not measured");
  EXPECT_NE(b_finding(checks).measured.find("ratio 0.5"), std::string::npos);
  inputs[3].summary.groups["one-demo"].metrics["data_efficiency"].mean = 0.85;
  const auto worse = check_findings(inputs);
  EXPECT_FALSE(*finding(worse, "A").holds);
}

// The defects the audit found: each makes its finding "not measurable", not yes or no.
TEST(PaperReference, AFindingWhosePreconditionFailsIsNotMeasurable) {
  {  // A′: the two variants of a seed executed different policies
    auto inputs = passing_inputs();
    inputs[0].runs[1].text_metrics["policy_sha256"] = "def";
    const auto checks = check_findings(inputs);
    const auto& f = finding(checks, "A2");
    EXPECT_FALSE(f.holds.has_value());
    EXPECT_NE(f.status().find("not measurable: the variants of seed(s) 1 executed different"),
              std::string::npos)
        << f.status();
  }
  {  // B: the box was taken away after the push had ended (at rest)
    auto inputs = passing_inputs();
    inputs[1].runs[0].metrics["box_speed_at_contact_loss_mps"] = 1e-5;
    const auto checks = check_findings(inputs);
    EXPECT_FALSE(b_finding(checks).holds.has_value());
    EXPECT_NE(b_finding(checks).status().find("box was at rest when taken away"), std::string::npos)
        << b_finding(checks).status();
  }
  {  // B: the attractor-only baseline does not work on the full push
    auto inputs = passing_inputs();
    inputs[1].summary.groups["attractor-only"].metrics["success_rate"].mean = 0.0;
    const auto checks = check_findings(inputs);
    EXPECT_FALSE(b_finding(checks).holds.has_value());
    EXPECT_NE(b_finding(checks).status().find("baseline reached the goal in 0 %"),
              std::string::npos);
  }
  {  // C: no successful run wiped two loops: consistency absent
    auto inputs = passing_inputs();
    inputs[2].summary.groups["free"].metrics.erase("consistency_m");
    const auto checks = check_findings(inputs);
    EXPECT_NE(finding(checks, "C").status().find("not measurable"), std::string::npos);
  }
}

TEST(PaperReference, ReflexStopsAreCountedPerVariantOrSaidToBeUnknown) {
  EXPECT_EQ(reflex_stops({run("a", 1, {})}), "no reflex information");
  EXPECT_EQ(reflex_stops({run("a", 1, {{"reflex", 1}}), run("a", 2, {{"reflex", 0}}),
                          run("b", 1, {{"reflex", 0}})}),
            "a 1, b 0");
}

}  // namespace
}  // namespace ilosa::report
