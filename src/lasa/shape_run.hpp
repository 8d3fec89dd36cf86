#pragma once
// One LASA run end to end (docs/lasa.md): load a shape, learn its GP dynamical system, roll out
// from every demonstration's first point, measure, and build the convergence maps; then write
// DIR/reproductions.csv and DIR/metrics.json, or a summary over several shapes.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lasa/dynamical_system.hpp"
#include "lasa/lasa_config.hpp"
#include "lasa/rollout.hpp"
#include "lasa/shape_data.hpp"

namespace ilosa::lasa {

/// The metrics of one reproduction (or their mean over a shape's demonstrations).
struct ReproductionMetrics {
  double dtw_mm = 0;
  double sea_mm2 = 0;
  double vrms_mm_per_s = 0;
  double end_error_mm = 0;
  double rollout_seconds = 0;
  int steps = 0;
  bool reached_goal = false;
};

struct ShapeRun {
  Shape shape;
  LasaConfig config;
  FieldTerms terms;  ///< the field of the reproductions (config.stabilizer, modulation)
  Eigen::Index training_samples = 0;
  std::optional<LearnedSystem> learned;
  std::vector<Rollout> reproductions;  ///< SI
  std::vector<ReproductionMetrics> demos;
  ReproductionMetrics mean;  ///< steps: the mean rounded down; reached_goal: all reached
  /// The convergence maps without and with the stabilising prior (absent if convergence_grid 0).
  std::optional<ConvergenceMap> without_prior, with_prior;
  double convergence_seconds = 0;
};

/// Runs one shape's CSV with `config`. Throws InvalidInput for bad data or config.
ShapeRun run_shape(const std::string& csv_path, const LasaConfig& config);

/// metrics.json's content: top-level means (dtw_mm, sea_mm2, vrms_mm_per_s, end_error_mm,
/// fit_seconds, rollout_seconds, …), `demos` (the same per demonstration), `convergence`.
nlohmann::ordered_json metrics_json(const ShapeRun& run);

/// Writes DIR/reproductions.csv (demo,t,x,y in the file's length unit) and DIR/metrics.json,
/// creating DIR, and with config.figures DIR/field.png and DIR/convergence.png.
void write_shape_outputs(const ShapeRun& run, const std::string& dir);

/// One row of the summary over shapes.
struct SummaryRow {
  std::string shape;
  ReproductionMetrics mean;
  double fit_seconds = 0;
  double convergence_without_prior = -1;  ///< fraction; < 0: no map
  double convergence_with_prior = -1;
};
SummaryRow summary_row(const ShapeRun& run);

/// Writes DIR/summary.csv and DIR/summary.md: one row per shape and a mean row.
void write_summary(const std::vector<SummaryRow>& rows, const std::string& dir);

}  // namespace ilosa::lasa
