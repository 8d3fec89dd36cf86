#include "report/atlas_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "experiments/metrics.hpp"

namespace ilosa::report {
namespace {

using experiments::RunRecord;

std::string label_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

// The level index of `record` for `factor` (-1 if the run has none of its values).
int level_of(const RunRecord& record, const AtlasFactor& factor) {
  const auto it = record.sweep_point.find(factor.key);
  if (it == record.sweep_point.end()) return -1;
  const auto found = std::find(factor.values.begin(), factor.values.end(), *it);
  return found == factor.values.end() ? -1 : static_cast<int>(found - factor.values.begin());
}

double metric_of(const RunRecord& record, const std::string& metric) {
  const auto it = record.metrics.find(metric);
  return it == record.metrics.end() ? kNoValue : it->second;
}

AtlasMainEffect main_effect(const std::vector<const RunRecord*>& runs, const AtlasFactor& factor,
                            std::size_t index, const std::string& metric) {
  AtlasMainEffect effect;
  effect.factor = index;
  for (std::size_t l = 0; l < factor.levels.size(); ++l) {
    std::map<std::uint64_t, std::vector<double>> per_seed;
    AtlasLevelEffect level;
    level.level = factor.levels[l];
    for (const RunRecord* r : runs) {
      const double value = metric_of(*r, metric);
      if (level_of(*r, factor) != static_cast<int>(l) || !std::isfinite(value)) continue;
      per_seed[r->seed].push_back(value);
      ++level.runs;
    }
    std::vector<double> seed_means;
    for (const auto& [seed, values] : per_seed)
      seed_means.push_back(experiments::mean_and_std(values).mean);
    if (!seed_means.empty()) {
      const auto m = experiments::mean_and_std(seed_means);
      level.mean = m.mean;
      level.seed_sd = m.std;
      level.seeds = static_cast<int>(m.n);
    }
    effect.levels.push_back(level);
  }
  return effect;
}

AtlasPairMap pair_map(const std::vector<const RunRecord*>& runs,
                      const std::vector<AtlasFactor>& factors, std::size_t row, std::size_t col,
                      const std::string& metric) {
  AtlasPairMap map;
  map.row_factor = row;
  map.col_factor = col;
  const auto n_rows = static_cast<Eigen::Index>(factors[row].levels.size());
  const auto n_cols = static_cast<Eigen::Index>(factors[col].levels.size());
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n_rows, n_cols);
  map.runs = Eigen::MatrixXi::Zero(n_rows, n_cols);
  for (const RunRecord* r : runs) {
    const int i = level_of(*r, factors[row]), j = level_of(*r, factors[col]);
    const double value = metric_of(*r, metric);
    if (i < 0 || j < 0 || !std::isfinite(value)) continue;
    sum(i, j) += value;
    ++map.runs(i, j);
  }
  map.mean = Eigen::MatrixXd::Constant(n_rows, n_cols, kNoValue);
  for (Eigen::Index i = 0; i < n_rows; ++i)
    for (Eigen::Index j = 0; j < n_cols; ++j)
      if (map.runs(i, j) > 0) map.mean(i, j) = sum(i, j) / map.runs(i, j);
  return map;
}

std::vector<AtlasCombination> combinations(const std::vector<const RunRecord*>& runs,
                                           const std::vector<AtlasFactor>& factors) {
  std::map<std::string, std::vector<const RunRecord*>> groups;
  for (const RunRecord* r : runs) groups[r->group].push_back(r);
  std::vector<AtlasCombination> out;
  for (const auto& [group, members] : groups) {
    AtlasCombination c;
    c.group = group;
    for (const auto& f : factors) {
      const int l = level_of(*members.front(), f);
      c.levels.push_back(l < 0 ? "?" : f.levels[static_cast<std::size_t>(l)]);
    }
    std::vector<double> success, goal_error, wall;
    for (const RunRecord* r : members) {
      ++c.runs;
      wall.push_back(r->wall_s);
      c.wall_total_s += r->wall_s;
      if (!r->ok) {
        ++c.failed;
        continue;
      }
      success.push_back(metric_of(*r, "success_rate"));
      goal_error.push_back(metric_of(*r, "goal_error_m"));
    }
    const auto s = experiments::mean_and_std(success);
    const auto g = experiments::mean_and_std(goal_error);
    c.success_rate = s.n > 0 ? s.mean : kNoValue;
    c.goal_error_m = g.n > 0 ? g.mean : kNoValue;
    c.wall_mean_s = experiments::mean_and_std(wall).mean;
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), better_combination);
  return out;
}

}  // namespace

std::vector<std::string> atlas_heat_map_metrics(const experiments::ExperimentDefinition& e) {
  const auto atlas = e.document.value("atlas", nlohmann::json::object());
  std::vector<std::string> metrics;
  for (auto it = atlas.begin(); it != atlas.end(); ++it)
    require(it.key() == "heat_maps", e.source, ": atlas.", it.key(),
            ": unknown key; known keys here: heat_maps");
  const auto list =
      atlas.value("heat_maps", nlohmann::json::array({"success_rate", "goal_error_m"}));
  require(list.is_array() && !list.empty(), e.source,
          ": atlas.heat_maps: must be a non-empty list of metric names, got ", JsonText(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    require(list[i].is_string() && !list[i].get<std::string>().empty(), e.source,
            ": atlas.heat_maps[", i, "]: must be a metric name, got ", JsonText(list[i]));
    metrics.push_back(list[i].get<std::string>());
  }
  return metrics;
}

bool better_combination(const AtlasCombination& a, const AtlasCombination& b) {
  const auto key = [](double value, bool higher_is_better) {
    if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
    return higher_is_better ? -value : value;
  };
  const double sa = key(a.success_rate, true), sb = key(b.success_rate, true);
  if (sa != sb) return sa < sb;
  return key(a.goal_error_m, false) < key(b.goal_error_m, false);
}

AtlasAnalysis analyse_atlas(const experiments::ExperimentDefinition& experiment,
                            const std::vector<RunRecord>& records) {
  AtlasAnalysis a;
  a.experiment = experiment.name;
  a.heat_map_metrics = atlas_heat_map_metrics(experiment);
  for (const auto& axis : experiment.sweep) {
    AtlasFactor f;
    f.key = axis.path;
    const auto dot = axis.path.rfind('.');
    f.name = dot == std::string::npos ? axis.path : axis.path.substr(dot + 1);
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      f.values.push_back(axis.point_value(i));
      f.levels.push_back(label_text(axis.point_value(i)));
    }
    a.factors.push_back(std::move(f));
  }
  a.runs_expected = static_cast<int>(experiments::plan_runs(experiment, &a.skipped).size());
  for (const auto& variant : experiment.variants) {
    AtlasTask task;
    task.task = variant.name;
    std::vector<const RunRecord*> runs, ok_runs;
    for (const auto& r : records) {
      if (r.variant != variant.name) continue;
      runs.push_back(&r);
      ++task.runs;
      task.wall_total_s += r.wall_s;
      if (r.ok)
        ok_runs.push_back(&r);
      else
        ++task.failed;
    }
    for (const auto& metric : a.heat_map_metrics) {
      AtlasMetricView view;
      view.metric = metric;
      for (std::size_t i = 0; i < a.factors.size(); ++i) {
        view.main_effects.push_back(main_effect(ok_runs, a.factors[i], i, metric));
        if (a.factors[i].levels.size() < 2) continue;
        for (std::size_t j = i + 1; j < a.factors.size(); ++j)
          if (a.factors[j].levels.size() >= 2)
            view.pairs.push_back(pair_map(ok_runs, a.factors, i, j, metric));
      }
      task.metrics.push_back(std::move(view));
    }
    task.combinations = combinations(runs, a.factors);
    a.runs_found += task.runs;
    a.failed += task.failed;
    a.wall_total_s += task.wall_total_s;
    a.tasks.push_back(std::move(task));
  }
  return a;
}

}  // namespace ilosa::report
