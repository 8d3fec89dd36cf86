#include "lasa/shape_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "hyperopt/status.hpp"
#include "lasa/figures.hpp"
#include "lasa/metrics.hpp"

namespace ilosa::lasa {
namespace {

constexpr double kMillimetre = 1e-3;

// The convergence maps compare the field without and with a stabilising prior. A recipe whose
// field has none (the registry's "none") still gets both maps, the second with ILoSA's prior
// (Eq. 6), to show what a prior would add; any other stabiliser is its own prior.
const char* const kNoStabilizer = "none";
const char* const kPriorOfTheMaps = "variance-gradient";

std::string map_prior(const LasaConfig& config) {
  return config.stabilizer == kNoStabilizer ? kPriorOfTheMaps : config.stabilizer;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

VelocityField field_of(const GpDynamicalSystem& system, FieldTerms terms) {
  return [&system, terms](const Eigen::Vector2d& x) { return system.velocity(x, terms); };
}

void build_convergence_maps(ShapeRun& run) {
  const auto& system = run.learned->system;
  Eigen::Vector2d lower = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d upper = -lower;
  std::vector<double> steps;
  double longest = 0;
  for (const auto& d : run.shape.demos) {
    lower = lower.cwiseMin(d.position.colwise().minCoeff().transpose());
    upper = upper.cwiseMax(d.position.colwise().maxCoeff().transpose());
    steps.push_back(d.time_step());
    longest = std::max(longest, d.duration());
  }
  const Eigen::Vector2d pad = run.config.convergence_margin * (upper - lower);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const double dt = steps[steps.size() / 2];
  const int max_steps = rollout_steps(longest, dt, run.config.duration_factor);
  FieldTerms terms = run.terms;
  const auto start = std::chrono::steady_clock::now();
  for (bool prior : {false, true}) {
    terms.stabilizer = prior;
    auto map = convergence_map(field_of(system, terms), lower - pad, upper + pad,
                               run.config.convergence_grid, dt, max_steps, Eigen::Vector2d::Zero(),
                               run.config.goal_tolerance_m);
    (prior ? run.with_prior : run.without_prior) = std::move(map);
  }
  run.convergence_seconds = seconds_since(start);
}

nlohmann::ordered_json metrics_object(const ReproductionMetrics& m) {
  nlohmann::ordered_json o;
  o["dtw_mm"] = m.dtw_mm;
  o["sea_mm2"] = m.sea_mm2;
  o["vrms_mm_per_s"] = m.vrms_mm_per_s;
  o["end_error_mm"] = m.end_error_mm;
  o["rollout_seconds"] = m.rollout_seconds;
  o["steps"] = m.steps;
  o["reached_goal"] = m.reached_goal;
  return o;
}

nlohmann::ordered_json map_json(const ConvergenceMap& map) {
  nlohmann::ordered_json o;
  o["fraction"] = map.fraction();
  std::vector<int> reached(map.reached.begin(), map.reached.end());
  o["reached"] = reached;  // grid × grid, row-major with x fastest
  return o;
}

std::string format(double value, const char* spec) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, spec, value);
  return buffer;
}

}  // namespace

ShapeRun run_shape(const std::string& csv_path, const LasaConfig& config) {
  config.validate();
  ShapeRun run;
  run.config = config;
  run.shape = load_shape(csv_path, config.unit_m);
  run.terms = FieldTerms{config.stabilizer != kNoStabilizer, config.uncertainty_modulation,
                         config.modulation_threshold};
  const TrainingSet set = subsample(run.shape, config.first_sample, config.every);
  run.training_samples = set.X.rows();
  run.learned.emplace(learn_dynamical_system(set, config));
  auto& system = run.learned->system;
  // Always calibrated: the convergence map compares the field with and without the prior.
  system.calibrate_stabilizer(map_prior(config), config.stabilizer_max_speed_m_per_s);

  const auto field = field_of(system, run.terms);
  const Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  for (const auto& demo : run.shape.demos) {
    ReproductionMetrics m;
    const auto start = std::chrono::steady_clock::now();
    const double dt = demo.time_step();
    auto r = rollout(field, demo.position.row(0).transpose(), dt,
                     rollout_steps(demo.duration(), dt, config.duration_factor), goal,
                     config.goal_tolerance_m);
    m.rollout_seconds = seconds_since(start);
    Eigen::MatrixXd predicted(demo.position.rows(), 2);
    for (Eigen::Index k = 0; k < demo.position.rows(); ++k)
      predicted.row(k) = field(demo.position.row(k).transpose()).transpose();
    const Eigen::MatrixXd rep_mm = r.positions / kMillimetre;
    const Eigen::MatrixXd demo_mm = demo.position / kMillimetre;
    m.dtw_mm = dtw_distance(rep_mm, demo_mm);
    m.sea_mm2 = swept_error_area(rep_mm, demo_mm);
    m.vrms_mm_per_s = velocity_rms_error(predicted, demo.velocity) / kMillimetre;
    m.end_error_mm = end_error(r.positions, goal) / kMillimetre;
    m.steps = static_cast<int>(r.positions.rows()) - 1;
    m.reached_goal = r.reached_goal;
    run.demos.push_back(m);
    run.reproductions.push_back(std::move(r));
  }
  const double n = static_cast<double>(run.demos.size());
  run.mean.reached_goal = true;
  long steps = 0;
  for (const auto& m : run.demos) {
    run.mean.dtw_mm += m.dtw_mm / n;
    run.mean.sea_mm2 += m.sea_mm2 / n;
    run.mean.vrms_mm_per_s += m.vrms_mm_per_s / n;
    run.mean.end_error_mm += m.end_error_mm / n;
    run.mean.rollout_seconds += m.rollout_seconds / n;
    run.mean.reached_goal = run.mean.reached_goal && m.reached_goal;
    steps += m.steps;
  }
  run.mean.steps = static_cast<int>(steps / static_cast<long>(run.demos.size()));
  if (config.convergence_grid > 0) build_convergence_maps(run);
  return run;
}

nlohmann::ordered_json metrics_json(const ShapeRun& run) {
  nlohmann::ordered_json out;
  out["shape"] = run.shape.name;
  out["dtw_mm"] = run.mean.dtw_mm;
  out["sea_mm2"] = run.mean.sea_mm2;
  out["vrms_mm_per_s"] = run.mean.vrms_mm_per_s;
  out["end_error_mm"] = run.mean.end_error_mm;
  out["fit_seconds"] = run.learned->fit_seconds;
  out["rollout_seconds"] = run.mean.rollout_seconds;
  out["fit_cpu_seconds"] = run.learned->fit_cpu_seconds;
  out["all_reached_goal"] = run.mean.reached_goal;
  const auto& training = run.learned->training;
  out["lml"] = training.log_marginal_likelihood;
  out["kernel"] = training.kernel->to_string();
  out["evaluations"] = training.evaluations;
  out["status"] = hyperopt::to_string(training.status);
  out["training_samples"] = run.training_samples;
  out["stabilizer_gain"] = run.learned->system.stabilizer_gain();
  nlohmann::ordered_json demos = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < run.demos.size(); ++i) {
    auto o = metrics_object(run.demos[i]);
    o["demo"] = i;
    demos.push_back(o);
  }
  out["demos"] = demos;
  if (run.without_prior && run.with_prior) {
    nlohmann::ordered_json c;
    c["grid"] = run.with_prior->grid;
    const Eigen::Vector2d lower = run.with_prior->lower / kMillimetre;
    const Eigen::Vector2d upper = run.with_prior->upper / kMillimetre;
    c["lower_mm"] = {lower.x(), lower.y()};
    c["upper_mm"] = {upper.x(), upper.y()};
    c["dt"] = run.with_prior->dt;
    c["max_steps"] = run.with_prior->max_steps;
    c["seconds"] = run.convergence_seconds;
    c["without_prior"] = map_json(*run.without_prior);
    c["with_prior"] = map_json(*run.with_prior);
    out["convergence"] = c;
  }
  out["config"] = config_to_json(run.config);
  return out;
}

void write_shape_outputs(const ShapeRun& run, const std::string& dir) {
  std::filesystem::create_directories(dir);
  Eigen::Index rows = 0;
  for (const auto& r : run.reproductions) rows += r.positions.rows();
  Eigen::MatrixXd values(rows, 4);
  Eigen::Index row = 0;
  for (std::size_t d = 0; d < run.reproductions.size(); ++d) {
    const auto& p = run.reproductions[d].positions;
    const double dt = run.shape.demos[d].time_step();
    for (Eigen::Index k = 0; k < p.rows(); ++k, ++row)
      values.row(row) << static_cast<double>(d), static_cast<double>(k) * dt,
          p(k, 0) / run.shape.unit_m, p(k, 1) / run.shape.unit_m;
  }
  CsvTable({"demo", "t", "x", "y"}, values).write(dir + "/reproductions.csv");
  write_file_atomically(dir + "/metrics.json", metrics_json(run).dump(2) + "\n");
  if (run.config.figures) {
    write_field_figure(run, dir + "/field.png");
    if (run.with_prior) write_convergence_figure(run, dir + "/convergence.png");
  }
}

SummaryRow summary_row(const ShapeRun& run) {
  SummaryRow row;
  row.shape = run.shape.name;
  row.mean = run.mean;
  row.fit_seconds = run.learned->fit_seconds;
  if (run.without_prior) row.convergence_without_prior = run.without_prior->fraction();
  if (run.with_prior) row.convergence_with_prior = run.with_prior->fraction();
  return row;
}

void write_summary(const std::vector<SummaryRow>& rows, const std::string& dir) {
  require(!rows.empty(), "lasa summary: no shapes");
  std::filesystem::create_directories(dir);
  SummaryRow mean;
  mean.shape = "mean";
  const double n = static_cast<double>(rows.size());
  mean.convergence_without_prior = mean.convergence_with_prior = 0;
  for (const auto& r : rows) {
    mean.mean.dtw_mm += r.mean.dtw_mm / n;
    mean.mean.sea_mm2 += r.mean.sea_mm2 / n;
    mean.mean.vrms_mm_per_s += r.mean.vrms_mm_per_s / n;
    mean.mean.end_error_mm += r.mean.end_error_mm / n;
    mean.mean.rollout_seconds += r.mean.rollout_seconds / n;
    mean.fit_seconds += r.fit_seconds / n;
    mean.convergence_without_prior += r.convergence_without_prior / n;
    mean.convergence_with_prior += r.convergence_with_prior / n;
  }
  // A mean over shapes only if every shape has its maps.
  for (const auto& r : rows)
    if (r.convergence_with_prior < 0)
      mean.convergence_without_prior = mean.convergence_with_prior = -1;
  std::vector<SummaryRow> all = rows;
  all.push_back(mean);
  std::string csv =
      "shape,dtw_mm,sea_mm2,vrms_mm_per_s,end_error_mm,fit_seconds,rollout_seconds,"
      "convergence_without_prior,convergence_with_prior\n";
  std::string md =
      "| shape | DTW (mm) | SEA (mm²) | V_rms (mm/s) | end error (mm) | fit (s) | roll-out (s) | "
      "converged without prior | with prior |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : all) {
    const bool has_map = r.convergence_with_prior >= 0;
    csv += r.shape + "," + format(r.mean.dtw_mm, "%.6g") + "," + format(r.mean.sea_mm2, "%.6g") +
           "," + format(r.mean.vrms_mm_per_s, "%.6g") + "," + format(r.mean.end_error_mm, "%.6g") +
           "," + format(r.fit_seconds, "%.6g") + "," + format(r.mean.rollout_seconds, "%.6g") +
           "," + (has_map ? format(r.convergence_without_prior, "%.6g") : "") + "," +
           (has_map ? format(r.convergence_with_prior, "%.6g") : "") + "\n";
    md += "| " + r.shape + " | " + format(r.mean.dtw_mm, "%.3f") + " | " +
          format(r.mean.sea_mm2, "%.1f") + " | " + format(r.mean.vrms_mm_per_s, "%.2f") + " | " +
          format(r.mean.end_error_mm, "%.3f") + " | " + format(r.fit_seconds, "%.2f") + " | " +
          format(r.mean.rollout_seconds, "%.4f") + " | " +
          (has_map ? format(100 * r.convergence_without_prior, "%.0f %%") : "–") + " | " +
          (has_map ? format(100 * r.convergence_with_prior, "%.0f %%") : "–") + " |\n";
  }
  write_file_atomically(dir + "/summary.csv", csv);
  write_file_atomically(dir + "/summary.md", md);
}

}  // namespace ilosa::lasa
