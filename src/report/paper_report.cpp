#include "report/paper_report.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <ostream>

#include "common/atomic_file.hpp"
#include "report/dependency_versions.hpp"
#include "report/findings.hpp"
#include "report/paper_reference.hpp"

namespace ilosa::report {
namespace {

std::string number(double value, const char* pattern = "%.3g") {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

bool measured(const experiments::MeanStd& m) { return m.n > 0 && std::isfinite(m.mean); }

// The rows of one experiment's table: per group, the metrics of the paper's table, with the
// median and quartiles beside mean ± sd (a few runaways can carry a mean).
std::vector<std::vector<std::string>> experiment_rows(const PaperExperimentResult& e) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& [group, g] : e.result.summary.groups) {
    for (const std::string& metric : table_metrics(e.spec.key)) {
      const auto it = g.metrics.find(metric);
      const MetricDisplay display = metric_display(metric);
      std::string mean = "–", median = "–";
      std::string n = "0";
      if (it != g.metrics.end() && measured(it->second)) {
        const auto& m = it->second;
        mean = number(m.mean * display.scale) + " ± " + number(m.std * display.scale);
        if (std::isfinite(m.median))
          median = number(m.median * display.scale) + " [" + number(m.q1 * display.scale) + ", " +
                   number(m.q3 * display.scale) + "]";
        n = std::to_string(m.n);
      }
      const auto paper = paper_value(e.spec.key, group, metric);
      rows.push_back(
          {group, display.label, mean, median, n, paper ? number(*paper * display.scale) : ""});
    }
    rows.push_back({group, "runs (failed)",
                    std::to_string(g.runs) + " (" + std::to_string(g.failed) + ")", "", "", ""});
  }
  return rows;
}

std::string mean_text(const experiments::GroupSummary& g, const std::string& metric,
                      double scale = 1) {
  const auto it = g.metrics.find(metric);
  if (it == g.metrics.end() || !measured(it->second)) return "–";
  return number(it->second.mean * scale);
}

// Speed fidelity: how fast the evaluation moved against the demonstration, per variant.
std::vector<std::vector<std::string>> speed_rows(const PaperExperimentResult& e) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& [group, g] : e.result.summary.groups) {
    rows.push_back({group, mean_text(g, "demo_peak_speed_mps"), mean_text(g, "eval_peak_speed_mps"),
                    mean_text(g, "eval_demo_peak_speed_ratio"), mean_text(g, "demo_mean_speed_mps"),
                    mean_text(g, "eval_mean_speed_mps"),
                    mean_text(g, "eval_demo_mean_speed_ratio")});
  }
  return rows;
}

// The robot's limits per variant: the evaluation roll-outs a reflex ended (by limit), and the
// largest accelerations of any run's evaluation against the data sheet's acceleration limits,
// which a torque-controlled Panda does not stop on (control/motion_peaks.hpp).
std::vector<std::vector<std::string>> limit_rows(const PaperExperimentResult& e) {
  struct Peak {
    double ratio = -1, tcp = -1;
    int joint = 0;
  };
  std::map<std::string, Peak> peaks;
  for (const auto& r : e.result.runs) {
    if (!r.ok) continue;
    Peak& p = peaks[r.group];
    const auto value = [&](const char* key) {
      const auto it = r.metrics.find(key);
      return it == r.metrics.end() || !std::isfinite(it->second) ? -1.0 : it->second;
    };
    if (value("peak_joint_acceleration_ratio") > p.ratio) {
      p.ratio = value("peak_joint_acceleration_ratio");
      p.joint = static_cast<int>(value("peak_joint_acceleration_joint"));
    }
    p.tcp = std::max(p.tcp, value("peak_tcp_acceleration_mps2"));
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& [group, g] : e.result.summary.groups) {
    std::string limits;
    for (const auto& [limit, n] : g.reflex_limits)
      limits += (limits.empty() ? " (" : ", ") + limit + " " + std::to_string(n);
    const Peak& p = peaks[group];
    rows.push_back(
        {group, std::to_string(g.reflexes) + (limits.empty() ? "" : limits + ")"),
         p.ratio < 0 ? "–" : number(p.ratio) + " (joint " + std::to_string(p.joint) + ")",
         p.tcp < 0 ? "–" : number(p.tcp)});
  }
  return rows;
}

bool shown_elsewhere(const std::string& metric, const std::vector<std::string>& listed) {
  static const std::vector<std::string> speed = {
      "demo_peak_speed_mps",           "eval_peak_speed_mps",
      "eval_demo_peak_speed_ratio",    "demo_mean_speed_mps",
      "eval_mean_speed_mps",           "eval_demo_mean_speed_ratio",
      "peak_joint_acceleration_ratio", "peak_joint_acceleration_joint",
      "peak_tcp_acceleration_mps2"};
  return std::find(listed.begin(), listed.end(), metric) != listed.end() ||
         std::find(speed.begin(), speed.end(), metric) != speed.end();
}

// Every other metric the runs recorded, compactly: one row per metric, one column per variant
// (means; "–" where a variant has none).
std::pair<std::vector<std::string>, std::vector<std::vector<std::string>>> other_metrics(
    const PaperExperimentResult& e) {
  const auto& listed = table_metrics(e.spec.key);
  std::vector<std::string> header = {"metric (mean per run)"};
  std::map<std::string, std::vector<std::string>> by_metric;
  std::size_t column = 0;
  const std::size_t groups = e.result.summary.groups.size();
  for (const auto& [group, g] : e.result.summary.groups) {
    header.push_back(group);
    for (const auto& [metric, value] : g.metrics) {
      if (shown_elsewhere(metric, listed) || !measured(value)) continue;
      auto& row = by_metric[metric];
      if (row.empty()) row.assign(groups, "–");
      row[column] = number(value.mean);
    }
    ++column;
  }
  std::vector<std::vector<std::string>> rows;
  for (auto& [metric, values] : by_metric) {
    std::vector<std::string> row = {"`" + metric + "`"};
    row.insert(row.end(), values.begin(), values.end());
    rows.push_back(std::move(row));
  }
  return {header, rows};
}

// The runs' per-loop tables (loops.csv), relative to the report directory.
std::vector<std::string> loop_tables(const PaperExperimentResult& e,
                                     const std::string& report_dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const auto& run : e.result.runs) {
    const fs::path file = fs::path(e.result.out_dir) / run.id / "loops.csv";
    if (fs::exists(file)) out.push_back(fs::relative(file, report_dir).string());
  }
  return out;
}

}  // namespace

ReportDocument build_paper_document(const PaperSuiteResult& suite,
                                    const std::vector<FigureRecord>& figures, bool quick,
                                    double total_seconds, const std::string& report_dir) {
  ReportDocument doc;
  doc.heading("ILoSA-C++: the paper's experiments in simulation", 1);
  doc.paragraph("Generated by `ilosa paper" + std::string(quick ? " --quick" : "") + "` on " +
                utc_now() + " in " + number(total_seconds, "%.1f") +
                " s. Every number in this report was computed by this run; the paper's numbers "
                "(Franzese et al., IROS 2021, real Franka Panda with people) stand beside them. "
                "The simulation replaces the robot by a Simbody model and the people by a "
                "seeded scripted teacher, so agreement is expected in kind, not in digits." +
                std::string(quick ? " This is a --quick run: fewer seeds, shorter phases and "
                                    "some variants dropped (its figures and tables say which)."
                                  : ""));

  std::vector<FindingInput> inputs;
  std::map<std::string, std::string> table_anchor;
  for (const auto& e : suite.experiments) {
    inputs.push_back({e.spec.key, e.result.summary, e.result.runs});
    table_anchor[e.spec.key] = anchor_of(e.spec.title);
  }
  doc.heading("Findings of the paper, checked on this run");
  doc.paragraph(
      "Each finding is measured only when its precondition holds on this run; otherwise it reads "
      "*not measurable* and says which precondition failed. The experiment links to its table; "
      "the figures are listed under [Figures](#figures).");
  std::vector<std::vector<std::string>> finding_rows;
  for (const FindingCheck& f : check_findings(inputs)) {
    const auto anchor = table_anchor.find(f.experiment);
    const std::string link = anchor == table_anchor.end()
                                 ? f.experiment
                                 : "[" + f.experiment + "](#" + anchor->second + ")";
    finding_rows.push_back({link, f.claim, f.precondition, f.measured, f.status()});
  }
  doc.table({"experiment", "claim", "precondition", "this run", "holds"}, finding_rows);

  for (const auto& e : suite.experiments) {
    doc.heading(e.spec.title);
    std::string seeds;
    for (const auto seed : e.definition.seeds)
      seeds += (seeds.empty() ? "" : ", ") + std::to_string(seed);
    doc.paragraph("Config `" + e.config_path + "`" + (e.definition.quick ? " (quick patch)" : "") +
                  ", experiment `" + e.definition.name + "`, seeds " + seeds + "; " +
                  std::to_string(e.result.runs.size()) + " runs, " +
                  std::to_string(e.result.failed) + " failed, " + number(e.seconds, "%.1f") +
                  " s. Results in `" + e.result.out_dir + "`.");
    if (!e.spec.note.empty()) doc.paragraph(e.spec.note);
    doc.table({"variant", "metric", "this run (mean ± sd)", "median [IQR]", "n", "paper"},
              experiment_rows(e));
    doc.paragraph(
        "Speed fidelity (m/s; peak and mean of |Δp|/0.1 s, the mean over the moving "
        "windows, the same estimator for the 10 Hz demonstration and the 100 Hz "
        "roll-out) and reflex stops per variant: " +
        reflex_stops(e.result.runs) + ".");
    doc.table(
        {"variant", "demo peak", "eval peak", "eval/demo", "demo mean", "eval mean", "eval/demo"},
        speed_rows(e));
    doc.paragraph(
        "The Panda's limits: evaluation roll-outs a reflex ended, and the largest acceleration "
        "of any run's evaluation (velocity differences per 1 ms tick) against the data sheet's "
        "acceleration limits — which bind the robot's motion generators, not a torque-controlled "
        "arm, so nothing stops on them (docs/control.md).");
    doc.table({"variant", "evaluation reflexes (limit)", "peak |q̈|/q̈_max (joint)",
               "peak TCP acceleration (m/s²; limit 13)"},
              limit_rows(e));
    const auto [other_header, other_rows] = other_metrics(e);
    if (!other_rows.empty()) doc.table(other_header, other_rows);
    const auto loops = loop_tables(e, report_dir);
    if (!loops.empty()) {
      std::string text =
          "Per-loop values (start, end, coverage, pressing fraction, mean normal "
          "force over time, task loop, wiped) of each run: ";
      for (std::size_t i = 0; i < loops.size(); ++i)
        text += (i ? ", " : "") + std::string("[") + loops[i] + "](" + loops[i] + ")";
      doc.paragraph(text + ".");
    }
    for (const auto& run : e.result.runs) {
      if (!run.ok) doc.paragraph("Run " + run.id + " failed: " + run.error);
    }
  }

  doc.heading("Figures");
  for (const FigureRecord& f : figures) {
    if (f.file.empty()) {
      doc.paragraph(f.caption + " — not drawn: " + f.skipped + ".");
    } else {
      doc.figure(f.caption, f.file, f.id);
    }
  }

  doc.heading("Configurations and seeds");
  for (const auto& e : suite.experiments) {
    doc.paragraph(e.spec.key + ": `" + e.config_path + "` as run" +
                  (e.definition.quick ? " (after its quick patch)" : "") + ":");
    doc.code(e.definition.document.dump(2));
  }

  doc.heading("Library versions");
  std::vector<std::vector<std::string>> versions;
  for (const auto& [package, version] : dependency_versions())
    versions.push_back({package, version});
  doc.table({"package", "version"}, versions);

  doc.heading("Run time");
  std::vector<std::vector<std::string>> times;
  for (const auto& e : suite.experiments) {
    times.push_back({e.spec.key, std::to_string(e.result.runs.size()),
                     std::to_string(e.result.failed), number(e.seconds, "%.1f")});
  }
  times.push_back({"all (with figures)", "", "", number(total_seconds, "%.1f")});
  doc.table({"experiment", "runs", "failed", "wall-clock s"}, times);
  return doc;
}

PaperReportResult write_paper_report(const PaperReportOptions& options) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  PaperReportResult result;
  const std::string& dir = options.suite.out_dir;
  // The suite validates every config before it creates DIR/runs/…: a refused suite leaves no
  // empty report folder.
  result.suite = run_paper_suite(options.suite);
  fs::create_directories(dir);
  if (options.suite.progress) *options.suite.progress << "[paper] figures" << std::endl;
  result.figures = render_paper_figures(result.suite, dir);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ReportDocument doc =
      build_paper_document(result.suite, result.figures, options.suite.quick, result.seconds, dir);
  result.markdown_path = (fs::path(dir) / "report.md").string();
  result.html_path = (fs::path(dir) / "report.html").string();
  write_file_atomically(result.markdown_path, doc.markdown());
  write_file_atomically(result.html_path,
                        doc.html(dir, "ILoSA-C++: the paper's experiments in simulation"));
  return result;
}

}  // namespace ilosa::report
