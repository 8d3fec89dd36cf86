#include "report/findings.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace ilosa::report {
namespace {

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

const FindingInput* find_input(const std::vector<FindingInput>& inputs, const std::string& key) {
  for (const auto& i : inputs)
    if (i.key == key) return &i;
  return nullptr;
}

const experiments::MeanStd* stats_of(const FindingInput* in, const std::string& group,
                                     const std::string& metric) {
  if (in == nullptr) return nullptr;
  const auto g = in->summary.groups.find(group);
  if (g == in->summary.groups.end()) return nullptr;
  const auto m = g->second.metrics.find(metric);
  if (m == g->second.metrics.end() || m->second.n == 0) return nullptr;
  return &m->second;
}

std::optional<double> mean_of(const FindingInput* in, const std::string& group,
                              const std::string& metric) {
  const auto* s = stats_of(in, group, metric);
  return s ? std::optional<double>(s->mean) : std::nullopt;
}

std::vector<const experiments::RunRecord*> runs_of(const FindingInput* in,
                                                   const std::string& group) {
  std::vector<const experiments::RunRecord*> out;
  if (in == nullptr) return out;
  for (const auto& r : in->runs)
    if (r.ok && r.group == group) out.push_back(&r);
  return out;
}

double metric_or_nan(const experiments::RunRecord& r, const std::string& key) {
  const auto it = r.metrics.find(key);
  return it == r.metrics.end() ? std::nan("") : it->second;
}

double sum_of(const FindingInput* in, const std::string& group, const std::string& metric) {
  double sum = 0;
  for (const auto* r : runs_of(in, group)) {
    const double v = metric_or_nan(*r, metric);
    if (std::isfinite(v)) sum += v;
  }
  return sum;
}

void add_reason(FindingCheck& check, const std::string& reason) {
  check.not_measurable += (check.not_measurable.empty() ? "" : "; ") + reason;
}

FindingCheck check_prior(const FindingInput* in) {
  FindingCheck c;
  c.experiment = "A2";
  c.claim =
      "the stabilising prior reduces the mean goal error under disturbance at least 5× (paper: "
      "33.7 cm → 3.3 cm, 3 of 5 runs diverged without it)";
  c.precondition =
      "both variants of every seed execute one taught policy (equal policy_sha256) under the same "
      "seeded pushes; reflex stops counted";
  const auto off = stats_of(in, "prior-off", "goal_error_m");
  const auto on = stats_of(in, "prior-on", "goal_error_m");
  if (!off || !on) {
    c.measured = "not measured in this run";
    return c;
  }
  std::map<std::uint64_t, std::map<std::string, std::string>> sha;
  for (const auto& r : in->runs)
    if (r.ok && (r.group == "prior-on" || r.group == "prior-off")) {
      const auto it = r.text_metrics.find("policy_sha256");
      sha[r.seed][r.group] = it == r.text_metrics.end() ? "" : it->second;
    }
  std::string differing;
  int paired = 0;
  for (const auto& [seed, by_group] : sha) {
    if (by_group.size() < 2) continue;
    ++paired;
    if (by_group.at("prior-on").empty() || by_group.at("prior-on") != by_group.at("prior-off"))
      differing += (differing.empty() ? "" : ", ") + std::to_string(seed);
  }
  if (paired == 0) add_reason(c, "no seed ran both variants");
  if (!differing.empty())
    add_reason(c, "the variants of seed(s) " + differing + " executed different policies");
  c.measured = "goal error mean " + format("%.3g", off->mean * 100) + " cm off vs " +
               format("%.3g", on->mean * 100) + " cm on (median " +
               format("%.3g", off->median * 100) + " vs " + format("%.3g", on->median * 100) +
               " cm); diverged roll-outs " +
               format("%.0f off, %.0f on", sum_of(in, "prior-off", "diverged_rollouts"),
                      sum_of(in, "prior-on", "diverged_rollouts")) +
               "; one policy in " + std::to_string(paired) +
               " seed(s); reflex stops: " + reflex_stops(in->runs);
  if (!c.not_measurable.empty()) return c;
  if (!(on->mean > 0)) {
    c.measured += ": no ratio (the prior-on error is 0)";
    return c;
  }
  c.measured += format(": ratio of means %.3g, of medians %.3g", off->mean / on->mean,
                       on->median > 0 ? off->median / on->median : std::nan(""));
  c.holds = off->mean / on->mean >= 5.0;
  return c;
}

FindingCheck check_contact_loss(const FindingInput* in) {
  FindingCheck c;
  c.experiment = "B";
  c.claim =
      "after contact loss, the peak TCP speed with variable stiffness and bounded attractor is "
      "≤ 0.6× that of attractor-only (paper: < 0.5×)";
  c.precondition = "in every contact-loss run the box was taken away while it moved at ≥ " +
                   format("%.0f", kMinBoxSpeedAtContactLossMps * 100) +
                   " cm/s; the attractor-only baseline is a working policy (its full push reaches "
                   "the goal in ≥ 2 of 3 seeds); reflex stops counted";
  const std::string vs = "variable-stiffness-contact-loss", ao = "attractor-only-contact-loss";
  const auto a = mean_of(in, vs, "peak_speed_after_contact_loss_mps");
  const auto b = mean_of(in, ao, "peak_speed_after_contact_loss_mps");
  if (in == nullptr || (!a && !b && runs_of(in, vs).empty())) {
    c.measured = "not measured in this run";
    return c;
  }
  for (const std::string& group : {vs, ao}) {
    const auto runs = runs_of(in, group);
    if (runs.empty()) add_reason(c, group + " has no runs");
    int still = 0, never = 0;
    for (const auto* r : runs) {
      const double speed = metric_or_nan(*r, "box_speed_at_contact_loss_mps");
      if (std::isnan(speed))
        ++never;
      else if (speed < kMinBoxSpeedAtContactLossMps)
        ++still;
    }
    if (never > 0)
      add_reason(c, group + ": " + std::to_string(never) + " run(s) never lost contact");
    if (still > 0)
      add_reason(c, group + ": the box was at rest when taken away in " + std::to_string(still) +
                        " run(s)");
  }
  const auto baseline = mean_of(in, "attractor-only", "success_rate");
  if (!baseline)
    add_reason(c, "the baseline's full push (variant attractor-only) was not run");
  else if (*baseline < 2.0 / 3.0 - 1e-9)
    add_reason(c, format("the attractor-only baseline reached the goal in %.0f %% of its full "
                         "pushes (needs ≥ 2 of 3)",
                         *baseline * 100));
  const auto progress_a = mean_of(in, vs, "push_progress_at_contact_loss");
  const auto speed_a = mean_of(in, vs, "speed_at_contact_loss_mps");
  c.measured = (a ? vs + format(" %.3g m/s", *a) : vs + " –") + ", " +
               (b ? ao + format(" %.3g m/s", *b) : ao + " –");
  if (progress_a && speed_a)
    c.measured += format(
        " (variable stiffness: contact lost at %.0f %% of the push, TCP at %.3g "
        "m/s)",
        *progress_a * 100, *speed_a);
  c.measured += "; reflex stops: " + reflex_stops(in->runs);
  if (!c.not_measurable.empty() || !a || !b) return c;
  if (!(*b > 0)) {
    c.measured += ": no ratio (the second is 0)";
    return c;
  }
  c.measured += format(": ratio %.3g", *a / *b);
  c.holds = *a / *b <= 0.6;
  return c;
}

FindingCheck check_wiping(const FindingInput* in) {
  FindingCheck c;
  c.experiment = "C";
  c.claim = "at least 5 wiped loops with consistency ≤ 1 cm (paper: 0.3 cm)";
  c.precondition =
      "successful runs with at least two wiped task loops (pad pressing ≥ 90 % of each pass "
      "about the board's loop centre, every cell covered)";
  const auto loops = mean_of(in, "free", "loops_wiped");
  if (!loops) {
    c.measured = "not measured in this run";
    return c;
  }
  const auto* consistency = stats_of(in, "free", "consistency_m");
  const double compared_loops = sum_of(in, "free", "consistency_loops");
  c.measured = format("%.3g loops wiped per run, %.0f task loops per run; ", *loops,
                      mean_of(in, "free", "loops_completed").value_or(std::nan("")));
  if (!consistency) {
    add_reason(c, "no successful run wiped two loops");
    c.measured += "consistency not computed";
    return c;
  }
  c.measured +=
      format("consistency %.3g cm over %.0f wiped loops of %.0f successful run(s)",
             consistency->mean * 100, compared_loops, static_cast<double>(consistency->n));
  c.holds = *loops >= 5 && consistency->mean <= 0.01;
  return c;
}

FindingCheck check_adaptation(const FindingInput* in) {
  FindingCheck c;
  c.experiment = "C";
  c.claim =
      "the person adapts the demonstrated free loop around the obstacle by correcting the running "
      "policy: success in at least half the runs (paper: data efficiency 83.1 % when adapting)";
  c.precondition =
      "the demonstrations were given without the obstacle; the person corrected (feedback)";
  const auto runs = runs_of(in, "obstacle");
  if (runs.empty()) {
    c.measured = "not measured in this run";
    return c;
  }
  int with_obstacle = 0;
  for (const auto* r : runs) {
    const auto& p =
        r->config["teacher"].value("demonstration_task_parameters", nlohmann::json::object());
    const double demo = p.contains("obstacle")
                            ? p["obstacle"].get<double>()
                            : r->config["task"]["parameters"].value("obstacle", 0.0);
    if (demo != 0.0) ++with_obstacle;
  }
  if (with_obstacle > 0)
    add_reason(c, std::to_string(with_obstacle) + " run(s) demonstrated with the obstacle");
  const auto feedback = mean_of(in, "obstacle", "feedback_steps");
  if (!feedback || !(*feedback > 0)) add_reason(c, "no corrections were given");
  const auto success = mean_of(in, "obstacle", "success_rate");
  const auto efficiency = mean_of(in, "obstacle", "data_efficiency");
  c.measured = format("success %.0f %%, data efficiency %.1f %%, obstacle hit in %.0f %% of runs",
                      success.value_or(std::nan("")) * 100, efficiency.value_or(std::nan("")) * 100,
                      mean_of(in, "obstacle", "obstacle_hit").value_or(std::nan("")) * 100);
  if (!c.not_measurable.empty() || !success) return c;
  c.holds = *success >= 0.5;
  return c;
}

FindingCheck check_success_and_efficiency(const FindingInput* in, const std::string& key) {
  FindingCheck c;
  c.experiment = key;
  c.claim = "success in every run, with data efficiency ≥ 90 % under the paper's update rule";
  c.precondition = "feedback given (data efficiency defined); rounds ended by the cap flagged";
  if (in == nullptr || in->summary.groups.empty()) {
    c.measured = "not measured in this run";
    return c;
  }
  bool holds = true;
  std::string measured;
  for (const auto& [group, g] : in->summary.groups) {
    const auto success = mean_of(in, group, "success_rate");
    const auto efficiency = mean_of(in, group, "data_efficiency");
    if (!success || !efficiency) {
      add_reason(c, group + ": no feedback, no data efficiency");
      continue;
    }
    measured += group + format(": success %.0f %%, data efficiency %.1f %%", *success * 100,
                               *efficiency * 100);
    const double capped = sum_of(in, group, "rounds_at_cap");
    if (capped > 0)
      measured += format(", %.0f of %.0f runs at the round cap (censored)", capped,
                         static_cast<double>(runs_of(in, group).size()));
    measured += "; ";
    holds = holds && *success == 1.0 && *efficiency >= 0.9 && g.failed == 0;
  }
  c.measured = measured.empty() ? "–" : measured.substr(0, measured.size() - 2);
  if (c.not_measurable.empty()) c.holds = holds;
  return c;
}

}  // namespace

std::string FindingCheck::status() const {
  if (!not_measurable.empty()) return "not measurable: " + not_measurable;
  if (!holds) return "not measured";
  return *holds ? "yes" : "no";
}

std::string reflex_stops(const std::vector<experiments::RunRecord>& runs) {
  std::map<std::string, int> stops;
  bool any = false;
  for (const auto& r : runs) {
    if (!r.ok) continue;
    const auto it = r.metrics.find("reflex");
    stops[r.group] += 0;
    if (it == r.metrics.end()) continue;
    any = true;
    if (std::isfinite(it->second) && it->second > 0) stops[r.group] += 1;
  }
  if (!any) return "no reflex information";
  std::string out;
  for (const auto& [group, n] : stops)
    out += (out.empty() ? "" : ", ") + group + " " + std::to_string(n);
  return out;
}

std::vector<FindingCheck> check_findings(const std::vector<FindingInput>& inputs) {
  return {check_prior(find_input(inputs, "A2")),
          check_contact_loss(find_input(inputs, "B")),
          check_wiping(find_input(inputs, "C")),
          check_adaptation(find_input(inputs, "C")),
          check_success_and_efficiency(find_input(inputs, "A"), "A"),
          check_success_and_efficiency(find_input(inputs, "D"), "D")};
}

}  // namespace ilosa::report
