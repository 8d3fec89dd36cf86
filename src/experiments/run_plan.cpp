#include "experiments/run_plan.hpp"

#include <cctype>
#include <cstdio>

#include "common/errors.hpp"

namespace ilosa::experiments {

std::string PlannedRun::id() const { return group + "/seed-" + std::to_string(seed); }

std::string label_of(const nlohmann::json& value) {
  const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  std::string out;
  for (char ch : text) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
    out += keep ? ch : '_';
  }
  if (out.empty() || out.front() == '.') out = "_" + out;
  // Long values (kernel specs) keep a readable head and a hash of the whole text.
  constexpr std::size_t kMaxLength = 40;
  if (out.size() > kMaxLength) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
    for (char ch : text) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ULL;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    out = out.substr(0, kMaxLength - 9) + "-" + std::string(hex).substr(0, 8);
  }
  return out;
}

std::vector<PlannedRun> plan_runs(const ExperimentDefinition& experiment,
                                  std::vector<SkippedGroup>* skipped) {
  std::vector<PlannedRun> runs;
  // Sweep points: a mixed-radix counter over the axes, the last axis fastest.
  std::size_t points = 1;
  for (const auto& axis : experiment.sweep) points *= axis.values.size();
  for (const auto& variant : experiment.variants) {
    for (std::size_t p = 0; p < points; ++p) {
      nlohmann::json run_part = experiment.run_part;
      run_part.merge_patch(variant.patch);
      nlohmann::json point = nlohmann::json::object();
      std::string group = variant.name;
      std::size_t rest = p;
      std::vector<std::size_t> digits(experiment.sweep.size());
      for (std::size_t a = experiment.sweep.size(); a-- > 0;) {
        digits[a] = rest % experiment.sweep[a].values.size();
        rest /= experiment.sweep[a].values.size();
      }
      for (std::size_t a = 0; a < experiment.sweep.size(); ++a) {
        const auto& axis = experiment.sweep[a];
        const auto value = axis.point_value(digits[a]);
        axis.apply(run_part, digits[a]);
        point[axis.path] = value;
        const auto dot = axis.path.rfind('.');
        group +=
            "+" + axis.path.substr(dot == std::string::npos ? 0 : dot + 1) + "=" + label_of(value);
      }
      if (const SkipRule* rule = skipping_rule(experiment.skip, variant.name, point)) {
        if (skipped != nullptr) skipped->push_back({group, variant.name, point, rule->reason});
        continue;
      }
      const RunConfig config = parse_run_config(run_part, "variants." + variant.name);
      for (std::size_t s = 0; s < experiment.seeds.size(); ++s) {
        PlannedRun run;
        run.index = runs.size();
        run.group = group;
        run.variant = variant.name;
        run.sweep_point = point;
        run.seed = experiment.seeds[s];
        run.seed_index = s;
        run.config = config;
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

Shard parse_shard(const std::string& text, const std::string& field) {
  const auto slash = text.find('/');
  Shard shard;
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < text.size();
  if (ok) {
    try {
      std::size_t used_i = 0, used_n = 0;
      shard.index = std::stoi(text.substr(0, slash), &used_i);
      shard.count = std::stoi(text.substr(slash + 1), &used_n);
      ok = used_i == slash && used_n == text.size() - slash - 1;
    } catch (const std::exception&) {
      ok = false;
    }
  }
  ok = ok && shard.count >= 1 && shard.index >= 0 && shard.index < shard.count;
  require(ok, field, ": must be I/N with 0 <= I < N (e.g. 0/4), got '", text, "'");
  return shard;
}

std::vector<PlannedRun> select_shard(const std::vector<PlannedRun>& runs, const Shard& shard) {
  std::vector<PlannedRun> out;
  for (const auto& run : runs)
    if (run.index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index))
      out.push_back(run);
  return out;
}

}  // namespace ilosa::experiments
