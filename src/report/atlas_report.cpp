#include "report/atlas_report.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "experiments/runner.hpp"

namespace ilosa::report {
namespace {

constexpr std::size_t kRankedShown = 5;  // best and worst combinations listed per task

std::string number(double value, const char* pattern = "%.3g") {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string levels_text(const AtlasAnalysis& a, const AtlasCombination& c) {
  std::string text;
  for (std::size_t f = 0; f < a.factors.size(); ++f)
    text += (text.empty() ? "" : ", ") + a.factors[f].name + " " + c.levels[f];
  return text;
}

std::vector<std::string> combination_row(const AtlasAnalysis& a, const AtlasCombination& c) {
  std::vector<std::string> row = c.levels;
  row.push_back(number(c.success_rate, "%.2f"));
  row.push_back(number(c.goal_error_m * 100, "%.3g"));
  row.push_back(std::to_string(c.runs) +
                (c.failed ? " (" + std::to_string(c.failed) + " failed)" : ""));
  row.push_back(number(c.wall_mean_s, "%.2f"));
  (void)a;
  return row;
}

std::vector<std::string> combination_header(const AtlasAnalysis& a) {
  std::vector<std::string> header;
  for (const auto& f : a.factors) header.push_back(f.name);
  for (const char* h : {"success", "goal error [cm]", "runs", "run time [s/run]"})
    header.push_back(h);
  return header;
}

void task_section(ReportDocument& doc, const AtlasAnalysis& a, const AtlasTask& task,
                  const std::vector<AtlasFigure>& figures) {
  doc.heading("Task: " + task.task);
  doc.paragraph(std::to_string(task.runs) + " runs (" + std::to_string(task.failed) +
                " failed) in " + std::to_string(task.combinations.size()) +
                " combinations; the runs' wall time adds up to " +
                number(task.wall_total_s, "%.1f") + " s.");
  for (const auto& f : figures) {
    if (f.task != task.task) continue;
    if (f.file.empty())
      doc.paragraph("Heat map of " + f.metric + ": not drawn, " + f.caption + ".");
    else
      doc.figure(f.caption, f.file);
  }
  for (const auto& view : task.metrics) {
    doc.heading("Main effects on " + view.metric + " (" + task.task + ")", 3);
    doc.paragraph(
        "Per level: the mean over seeds of the per-seed mean over every run with that "
        "level, ± the sample sd of those per-seed means (the spread over seeds).");
    std::vector<std::vector<std::string>> rows;
    for (const auto& effect : view.main_effects) {
      for (const auto& level : effect.levels) {
        rows.push_back({a.factors[effect.factor].name, level.level,
                        level.seeds >= 2
                            ? number(level.mean, "%.3g") + " ± " + number(level.seed_sd, "%.2g")
                            : number(level.mean, "%.3g") + " (one seed)",
                        std::to_string(level.seeds), std::to_string(level.runs)});
      }
    }
    doc.table({"factor", "level", view.metric + " (mean ± sd over seeds)", "seeds", "runs"}, rows);
  }
  doc.heading("Best and worst combinations (" + task.task + ")", 3);
  doc.paragraph("Ranked by success rate, then goal error (mean over seeds).");
  std::vector<std::vector<std::string>> ranked;
  const auto& c = task.combinations;
  const std::size_t shown = std::min(kRankedShown, c.size());
  for (std::size_t i = 0; i < shown; ++i) {
    auto row = combination_row(a, c[i]);
    row.insert(row.begin(), "best " + std::to_string(i + 1));
    ranked.push_back(row);
  }
  for (std::size_t i = std::max(shown, c.size() - std::min(kRankedShown, c.size())); i < c.size();
       ++i) {
    auto row = combination_row(a, c[i]);
    row.insert(row.begin(), "worst " + std::to_string(c.size() - i));
    ranked.push_back(row);
  }
  auto header = combination_header(a);
  header.insert(header.begin(), "rank");
  doc.table(header, ranked);
  if (!c.empty())
    doc.paragraph("Best: " + levels_text(a, c.front()) + ". Worst: " + levels_text(a, c.back()) +
                  ".");
}

}  // namespace

ReportDocument build_atlas_document(const AtlasAnalysis& a, const std::vector<AtlasFigure>& figures,
                                    const experiments::ExperimentDefinition& experiment,
                                    double run_seconds, int jobs) {
  ReportDocument doc;
  doc.heading("Ablation atlas: " + a.experiment, 1);
  std::string intro =
      "From `" + experiment.source + "`" + (experiment.quick ? " (its quick slice)" : "") + ": " +
      std::to_string(a.runs_found) + " of " + std::to_string(a.runs_expected) +
      " planned runs found, " + std::to_string(a.failed) +
      " failed. The runs' wall time adds up to " + number(a.wall_total_s, "%.1f") + " s";
  if (run_seconds > 0)
    intro += "; this command ran them in " + number(run_seconds, "%.1f") + " s on " +
             std::to_string(jobs) + " thread(s)";
  doc.paragraph(intro +
                ". Every number here is computed from the runs in this directory "
                "(runs.csv has one row per run).");
  if (a.runs_found < a.runs_expected)
    doc.paragraph("**Incomplete**: " + std::to_string(a.runs_expected - a.runs_found) +
                  " planned runs have no result (a failed shard? `ilosa sweep --slurm --resume`).");

  doc.heading("Factors");
  std::vector<std::vector<std::string>> factor_rows;
  std::string tasks;
  for (const auto& t : a.tasks) tasks += (tasks.empty() ? "" : ", ") + t.task;
  factor_rows.push_back({"task (variant)", tasks});
  for (const auto& f : a.factors) {
    std::string levels;
    for (const auto& l : f.levels) levels += (levels.empty() ? "" : ", ") + l;
    factor_rows.push_back({f.name + " (`" + f.key + "`)", levels});
  }
  std::string seeds;
  for (auto s : experiment.seeds) seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  factor_rows.push_back({"seed", seeds});
  doc.table({"factor", "levels"}, factor_rows);
  if (!a.skipped.empty()) {
    std::map<std::string, int> reasons;
    for (const auto& s : a.skipped) ++reasons[s.reason];
    std::string text = "Skipped by the config's rules (not run): ";
    bool first = true;
    for (const auto& [reason, count] : reasons) {
      text += (first ? "" : "; ") + std::to_string(count) + " combinations, because " + reason;
      first = false;
    }
    doc.paragraph(text + ".");
  }

  for (const auto& task : a.tasks) task_section(doc, a, task, figures);

  doc.heading("Every combination and its run time");
  for (const auto& task : a.tasks) {
    doc.heading(task.task, 3);
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : task.combinations) rows.push_back(combination_row(a, c));
    doc.table(combination_header(a), rows);
  }
  doc.heading("Configuration");
  doc.paragraph("`" + experiment.source + "` as run" +
                (experiment.quick ? " (after its quick patch)" : "") + ":");
  doc.code(experiment.document.dump(2));
  return doc;
}

AtlasResult run_atlas(const AtlasOptions& options) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  const auto experiment = experiments::read_experiment(options.config, options.quick);
  atlas_heat_map_metrics(experiment);  // a bad atlas section fails before anything runs
  AtlasResult result;
  result.out_dir = options.out_dir.empty() ? "out/" + experiment.name : options.out_dir;
  if (!options.report_only) {
    experiments::RunnerOptions runner;
    runner.out_dir = result.out_dir;
    runner.jobs = options.jobs;
    runner.resume = options.resume;
    runner.progress = options.progress;
    if (options.progress)
      *options.progress << "[atlas] " << experiments::plan_runs(experiment).size() << " runs on "
                        << options.jobs << " thread(s) into " << result.out_dir << std::endl;
    experiments::run_experiment(experiment, runner);
    result.run_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } else {
    require(fs::exists(fs::path(result.out_dir) / "experiment.json"), "--report-only: '",
            result.out_dir, "' holds no results (no experiment.json)");
    experiments::write_summary(result.out_dir);  // summary.json and runs.csv of what is there
  }
  const auto records = experiments::read_run_records(result.out_dir);
  result.analysis = analyse_atlas(experiment, records);
  result.failed = result.analysis.failed;
  result.figures = render_atlas_figures(result.analysis, result.out_dir);
  const ReportDocument doc = build_atlas_document(result.analysis, result.figures, experiment,
                                                  result.run_seconds, options.jobs);
  result.markdown_path = (fs::path(result.out_dir) / "atlas.md").string();
  result.html_path = (fs::path(result.out_dir) / "atlas.html").string();
  write_file_atomically(result.markdown_path, doc.markdown());
  write_file_atomically(result.html_path,
                        doc.html(result.out_dir, "Ablation atlas: " + experiment.name));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ilosa::report
