#include "experiments/result_files.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"
#include "common/json_text.hpp"
#include "experiments/reflex_record.hpp"
#include "experiments/runs_table.hpp"

namespace ilosa::experiments {
namespace fs = std::filesystem;
namespace {

nlohmann::json parse_json_file(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(path + ": not valid JSON: " + e.what());
  }
}

void require_format(const nlohmann::json& d, const char* format, const std::string& source) {
  require(d.is_object() && d.value("format", "") == format, source, ": not an '", format, "' file");
  require(d.value("version", 0) == kResultVersion, source, ": version ", d.value("version", 0),
          " is not supported (this program reads ", kResultVersion, ")");
}

nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double number_from(const nlohmann::json& v, const std::string& source, const std::string& key) {
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  require(v.is_number(), source, ": ", key, " must be a number or null, got ", JsonText(v));
  return v.get<double>();
}

}  // namespace

nlohmann::json RunRecord::to_json() const {
  nlohmann::json d = {{"format", kRunFormat},
                      {"version", kResultVersion},
                      {"id", id},
                      {"group", group},
                      {"variant", variant},
                      {"sweep_point", sweep_point},
                      {"seed", seed},
                      {"status", ok ? "ok" : "failed"},
                      {"wall_s", wall_s},
                      {"config", config}};
  if (!ok) d["error"] = error;
  if (!model_error.empty()) d["model_error"] = model_error;
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [key, value] : metrics) m[key] = number_or_null(value);
  for (const auto& [key, value] : text_metrics) m[key] = value;
  d["metrics"] = m;
  d["reflexes"] = reflexes;
  return d;
}

RunRecord RunRecord::from_json(const nlohmann::json& d, const std::string& source) {
  require_format(d, kRunFormat, source);
  RunRecord r;
  try {
    r.id = d.at("id").get<std::string>();
    r.group = d.at("group").get<std::string>();
    r.variant = d.at("variant").get<std::string>();
    r.sweep_point = d.at("sweep_point");
    r.seed = d.at("seed").get<std::uint64_t>();
    r.config = d.at("config");
    r.ok = d.at("status").get<std::string>() == "ok";
    r.error = d.value("error", "");
    r.model_error = d.value("model_error", "");
    r.wall_s = d.value("wall_s", 0.0);
    r.reflexes = d.value("reflexes", nlohmann::json::array());
    for (auto it = d.at("metrics").begin(); it != d.at("metrics").end(); ++it) {
      if (it->is_string())
        r.text_metrics[it.key()] = it->get<std::string>();
      else
        r.metrics[it.key()] = number_from(*it, source, "metrics." + it.key());
    }
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(source + ": malformed run record: " + e.what());
  }
  return r;
}

void write_run_record(const std::string& path, const RunRecord& record) {
  write_file_atomically(path, record.to_json().dump(2) + "\n");
}

RunRecord read_run_record(const std::string& path) {
  return RunRecord::from_json(parse_json_file(path), path);
}

nlohmann::json experiment_manifest(const ExperimentDefinition& experiment,
                                   const std::vector<PlannedRun>& runs) {
  nlohmann::json ids = nlohmann::json::array();
  for (const auto& run : runs) ids.push_back(run.id());
  return {{"format", kExperimentFormat},
          {"version", kResultVersion},
          {"name", experiment.name},
          {"source", experiment.source},
          {"quick", experiment.quick},
          {"document", experiment.document},
          {"runs", ids}};
}

nlohmann::json Summary::to_json() const {
  nlohmann::json variants = nlohmann::json::object();
  for (const auto& [name, g] : groups) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& [key, ms] : g.metrics)
      metrics[key] = {{"mean", number_or_null(ms.mean)},
                      {"std", number_or_null(ms.std)},
                      {"n", ms.n},
                      {"median", number_or_null(ms.median)},
                      {"q1", number_or_null(ms.q1)},
                      {"q3", number_or_null(ms.q3)}};
    variants[name] = {{"variant", g.variant},   {"sweep_point", g.sweep_point},
                      {"runs", g.runs},         {"failed", g.failed},
                      {"reflexes", g.reflexes}, {"reflex_limits", g.reflex_limits},
                      {"metrics", metrics}};
  }
  return {{"format", kSummaryFormat},
          {"version", kResultVersion},
          {"experiment", experiment},
          {"runs_expected", runs_expected},
          {"runs_found", runs_found},
          {"complete", runs_expected > 0 && runs_found >= runs_expected},
          {"missing_runs", missing_runs},
          {"variants", variants}};
}

Summary Summary::from_json(const nlohmann::json& d, const std::string& source) {
  require_format(d, kSummaryFormat, source);
  Summary s;
  try {
    s.experiment = d.at("experiment").get<std::string>();
    s.runs_expected = d.at("runs_expected").get<int>();
    s.runs_found = d.at("runs_found").get<int>();
    s.missing_runs = d.value("missing_runs", std::vector<std::string>());
    for (auto it = d.at("variants").begin(); it != d.at("variants").end(); ++it) {
      GroupSummary g;
      g.variant = it->at("variant").get<std::string>();
      g.sweep_point = it->at("sweep_point");
      g.runs = it->at("runs").get<int>();
      g.failed = it->at("failed").get<int>();
      g.reflexes = it->value("reflexes", 0);
      g.reflex_limits = it->value("reflex_limits", std::map<std::string, int>());
      for (auto m = it->at("metrics").begin(); m != it->at("metrics").end(); ++m) {
        MeanStd ms;
        ms.mean = number_from(m->at("mean"), source, m.key() + ".mean");
        ms.std = number_from(m->at("std"), source, m.key() + ".std");
        ms.n = m->at("n").get<std::size_t>();
        // Summaries written before the robust statistics have none: NaN, not made up.
        for (auto [field, target] : {std::pair<const char*, double*>{"median", &ms.median},
                                     {"q1", &ms.q1},
                                     {"q3", &ms.q3}})
          *target = m->contains(field) ? number_from(m->at(field), source, m.key() + "." + field)
                                       : std::numeric_limits<double>::quiet_NaN();
        g.metrics[m.key()] = ms;
      }
      s.groups[it.key()] = std::move(g);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(source + ": malformed summary: " + e.what());
  }
  return s;
}

Summary summarize(const std::vector<RunRecord>& records, const std::string& experiment,
                  int runs_expected) {
  Summary s;
  s.experiment = experiment;
  s.runs_expected = runs_expected;
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
  for (const auto& r : records) {
    ++s.runs_found;
    auto& g = s.groups[r.group];
    g.variant = r.variant;
    g.sweep_point = r.sweep_point;
    ++g.runs;
    if (!r.ok) {
      ++g.failed;
      continue;
    }
    for (const auto& [limit, count] : count_evaluation_reflexes(r.reflexes)) {
      g.reflexes += count;
      g.reflex_limits[limit] += count;
    }
    for (const auto& [key, value] : r.metrics) values[r.group][key].push_back(value);
  }
  for (const auto& [group, metrics] : values)
    for (const auto& [key, list] : metrics) s.groups[group].metrics[key] = mean_and_std(list);
  return s;
}

std::vector<RunRecord> read_run_records(const std::string& dir) {
  require(fs::is_directory(dir), "results: '", dir, "' is not a directory");
  std::vector<std::string> paths;
  for (const auto& group : fs::directory_iterator(dir)) {
    if (!group.is_directory()) continue;
    for (const auto& run : fs::directory_iterator(group.path())) {
      const auto file = run.path() / "metrics.json";
      if (run.is_directory() && run.path().filename().string().rfind("seed-", 0) == 0 &&
          fs::exists(file))
        paths.push_back(file.string());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<RunRecord> records;
  for (const auto& p : paths) records.push_back(read_run_record(p));
  return records;
}

Summary write_summary(const std::string& dir) {
  std::string name;
  std::vector<std::string> planned;
  const auto manifest_path = (fs::path(dir) / "experiment.json").string();
  if (fs::exists(manifest_path)) {
    const auto manifest = parse_json_file(manifest_path);
    require_format(manifest, kExperimentFormat, manifest_path);
    name = manifest.value("name", "");
    planned = manifest.at("runs").get<std::vector<std::string>>();
  }
  const auto records = read_run_records(dir);
  Summary s = summarize(records, name, static_cast<int>(planned.size()));
  std::set<std::string> found;
  for (const auto& r : records) found.insert(r.id);
  for (const auto& id : planned)
    if (found.count(id) == 0) s.missing_runs.push_back(id);
  write_file_atomically((fs::path(dir) / "summary.json").string(), s.to_json().dump(2) + "\n");
  // The tidy table beside it, so that run, sweep and merge all leave one.
  write_file_atomically((fs::path(dir) / "runs.csv").string(), runs_csv(records));
  return s;
}

Summary read_summary(const std::string& path) {
  return Summary::from_json(parse_json_file(path), path);
}

namespace {

/// A run of a merge's inputs that `out` does not hold yet.
struct PlannedCopy {
  std::string dir;  ///< the input it comes from
  fs::path from, to;
  RunRecord record;
};

void require_same_result(const RunRecord& a, const RunRecord& b, const std::string& where_a,
                         const std::string& where_b) {
  require(a.to_json().at("metrics") == b.to_json().at("metrics") && a.ok == b.ok, "merge: run ",
          a.id, " is in two directories with different results ('", where_a, "' and '", where_b,
          "')");
}

}  // namespace

Summary merge_results(const std::vector<std::string>& inputs, const std::string& out) {
  require(!inputs.empty(), "merge: no result directories given");
  // Every input is read and every conflict found before anything is written, so that a merge
  // that fails leaves `out` as it was: no empty folder, no half of the runs.
  const auto out_manifest_path = (fs::path(out) / "experiment.json").string();
  nlohmann::json manifest;
  if (fs::exists(out_manifest_path)) manifest = parse_json_file(out_manifest_path);
  for (const auto& dir : inputs) {
    const auto path = (fs::path(dir) / "experiment.json").string();
    require(fs::exists(path), "merge: '", dir, "' has no experiment.json (not a result directory)");
    const auto m = parse_json_file(path);
    require_format(m, kExperimentFormat, path);
    if (manifest.is_null()) {
      manifest = m;
    } else {
      require(m.at("document") == manifest.at("document") && m.at("quick") == manifest.at("quick"),
              "merge: '", dir, "' holds results of a different experiment (or quick mode) than '",
              out, "' (", m.value("name", ""), " vs ", manifest.value("name", ""), ")");
    }
  }
  std::vector<PlannedCopy> copies;
  for (const auto& dir : inputs) {
    if (fs::exists(out) && fs::equivalent(dir, out)) continue;
    for (auto& record : read_run_records(dir)) {
      const fs::path to = fs::path(out) / record.id;
      if (fs::exists(to / "metrics.json")) {
        require_same_result(record, read_run_record((to / "metrics.json").string()), dir, out);
        continue;
      }
      const auto planned = std::find_if(copies.begin(), copies.end(),
                                        [&](const PlannedCopy& c) { return c.to == to; });
      if (planned != copies.end()) {
        require_same_result(record, planned->record, dir, planned->dir);
        continue;
      }
      const fs::path from = fs::path(dir) / record.id;
      copies.push_back({dir, from, to, std::move(record)});
    }
  }
  fs::create_directories(out);
  for (const auto& copy : copies) {
    fs::create_directories(copy.to.parent_path());
    // Copy to a temporary name, then rename: a reader never sees half a run directory.
    const fs::path temporary = copy.to.string() + ".merging";
    fs::remove_all(temporary);
    fs::copy(copy.from, temporary, fs::copy_options::recursive);
    fs::rename(temporary, copy.to);
  }
  write_file_atomically(out_manifest_path, manifest.dump(2) + "\n");
  return write_summary(out);
}

}  // namespace ilosa::experiments
