#include "report/paper_figures.hpp"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "common/csv_table.hpp"
#include "common/errors.hpp"
#include "experiments/metrics.hpp"
#include "learners/model_file.hpp"
#include "report/learner_plane.hpp"
#include "viz/figure.hpp"
#include "viz/paper_figures.hpp"

namespace ilosa::report {
namespace {

namespace fs = std::filesystem;

// A successful run of the suite and where its files are.
struct RunRef {
  std::string key;
  const experiments::RunRecord* record = nullptr;
  std::string dir;
  std::string name() const { return key + "/" + record->id; }
};

// The first successful run of `group` in experiment `key` (plan order: the lowest seed).
std::optional<RunRef> first_run(const PaperSuiteResult& suite, const std::string& key,
                                const std::string& group) {
  for (const PaperExperimentResult& e : suite.experiments) {
    if (e.spec.key != key) continue;
    for (const experiments::RunRecord& r : e.result.runs) {
      if (r.group == group && r.ok) {
        return RunRef{key, &r, (fs::path(e.result.out_dir) / r.id).string()};
      }
    }
  }
  return std::nullopt;
}

std::unique_ptr<learners::IlosaLearner> load_run_model(const RunRef& run) {
  const std::string path = (fs::path(run.dir) / "model.json").string();
  if (!fs::exists(path)) return nullptr;
  return learners::load_model(path);
}

// One evaluation roll-out of a run's time series (phase 2).
struct Rollout {
  Eigen::VectorXd time_s;
  Eigen::MatrixXd position_m, velocity_mps, stiffness_n_per_m;  // T × 3
};

Rollout evaluation_rollout(const RunRef& run, int episode = 0) {
  Rollout out;
  const std::string path = (fs::path(run.dir) / "timeseries.csv").string();
  if (!fs::exists(path)) return out;
  const CsvTable table = CsvTable::read(path);
  const Eigen::MatrixXd ids = table.columns({"phase", "episode"});
  const Eigen::MatrixXd data =
      table.columns({"t", "x", "y", "z", "vx", "vy", "vz", "kx", "ky", "kz"});
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < table.rows(); ++i) {
    if (ids(i, 0) == 2 && ids(i, 1) == episode) rows.push_back(i);
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  out.time_s.resize(n);
  out.position_m.resize(n, 3);
  out.velocity_mps.resize(n, 3);
  out.stiffness_n_per_m.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto row = data.row(rows[static_cast<std::size_t>(k)]);
    out.time_s(k) = row(0);
    out.position_m.row(k) = row.segment<3>(1);
    out.velocity_mps.row(k) = row.segment<3>(4);
    out.stiffness_n_per_m.row(k) = row.segment<3>(7);
  }
  return out;
}

// One plane and window for every panel of a figure, so that its panels compare.
struct View {
  PlaneSection plane;
  PlaneWindow window;
};

// The plane is normal to `normal_axis` if given, else to the points' axis of least spread.
View view_of(const std::vector<const learners::IlosaLearner*>& learners,
             const Eigen::MatrixXd& extra_points, std::optional<int> normal_axis = std::nullopt) {
  Eigen::Index total = extra_points.rows();
  for (const auto* l : learners) total += l->size();
  Eigen::MatrixXd all(total, 3);
  Eigen::Index at = 0;
  for (const auto* l : learners) {
    const Eigen::MatrixXd X = l->state().positions_m;
    all.middleRows(at, X.rows()) = X;
    at += X.rows();
  }
  all.bottomRows(extra_points.rows()) = extra_points;
  View view;
  view.plane = normal_axis ? plane_through_median(all, *normal_axis) : plane_of_least_spread(all);
  view.window = padded_window(view.plane, all);
  return view;
}

LearnerPlaneFields sample(learners::IlosaLearner& learner, const View& view) {
  PlaneSampling sampling;
  sampling.arrows = 21;
  sampling.samples = 100;
  return sample_learner_plane(learner, view.plane, view.window, sampling);
}

// The executed path on the plane, and stiffness ellipses at a dozen points along it.
void add_rollout(viz::FieldPanel& panel, const Rollout& rollout, const PlaneSection& plane,
                 const std::string& label) {
  if (rollout.position_m.rows() < 2) return;
  panel.trajectories.push_back(
      {plane.project(rollout.position_m), label, viz::colors::kRed, false});
  const Eigen::Index n = rollout.position_m.rows();
  const int ellipses = static_cast<int>(std::min<Eigen::Index>(12, n));
  panel.ellipse_centers.resize(ellipses, 2);
  panel.stiffness.clear();
  for (int e = 0; e < ellipses; ++e) {
    const Eigen::Index i = (n - 1) * e / std::max(1, ellipses - 1);
    panel.ellipse_centers.row(e) = plane.project(rollout.position_m.row(i));
    Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
    K(0, 0) = rollout.stiffness_n_per_m(i, plane.axes[0]);
    K(1, 1) = rollout.stiffness_n_per_m(i, plane.axes[1]);
    panel.stiffness.push_back(K);
  }
}

FigureRecord save(const viz::Figure& figure, FigureRecord record, const std::string& runs,
                  const std::string& report_dir) {
  fs::create_directories(fs::path(report_dir) / "figures");
  record.file = "figures/" + record.id + ".png";
  figure.save_png((fs::path(report_dir) / record.file).string());
  record.caption += " Runs: " + runs + ".";
  return record;
}

std::unique_ptr<viz::Figure> single_panel_figure(const std::string& title) {
  viz::FigureOptions fo;
  fo.width_px = 800;
  fo.height_px = 680;
  fo.title = title;
  return std::make_unique<viz::Figure>(fo);
}

// Fig. 2 and the furrows: one vs three demonstrations of the unplugging skill.
std::vector<FigureRecord> unplug_figures(const PaperSuiteResult& suite,
                                         const std::string& report_dir) {
  FigureRecord fields{"fig2-unplug-fields",
                      "Fig. 2: attractor force K_s dx of the unplugging skill after one and "
                      "after three demonstrations.",
                      "", ""};
  FigureRecord furrows{"furrow-one-vs-three",
                       "Variance furrow of the attractor GP after one and after three "
                       "demonstrations (unplugging).",
                       "", ""};
  struct Source {
    std::string label;
    std::optional<RunRef> run;
    std::unique_ptr<learners::IlosaLearner> learner;
  };
  std::vector<Source> sources;
  for (const auto& [group, label] :
       {std::pair<std::string, std::string>{"one-demo", "one demonstration"},
        {"three-demos", "three demonstrations"}}) {
    Source s{label, first_run(suite, "A", group), nullptr};
    if (s.run) s.learner = load_run_model(*s.run);
    if (s.learner) sources.push_back(std::move(s));
  }
  if (sources.empty()) {
    fields.skipped = furrows.skipped = "no trained unplugging model in this suite";
    return {fields, furrows};
  }
  std::vector<const learners::IlosaLearner*> learners;
  for (const auto& s : sources) learners.push_back(s.learner.get());
  const View view = view_of(learners, Eigen::MatrixXd(0, 3));
  std::vector<viz::FieldPanel> field_panels;
  std::vector<viz::FurrowPanel> furrow_panels;
  std::string runs;
  for (auto& s : sources) {
    const LearnerPlaneFields f = sample(*s.learner, view);
    field_panels.push_back(
        field_panel(f, "K_s dx, " + s.label + " (" + view.plane.describe() + ")"));
    furrow_panels.push_back(furrow_panel(f, "variance, " + s.label));
    runs += (runs.empty() ? "" : ", ") + s.run->name();
  }
  if (sources.size() == 2) {
    fields = save(*viz::make_unplug_fields_figure(field_panels[0], field_panels[1]), fields, runs,
                  report_dir);
    furrows = save(*viz::make_variance_furrows_figure(furrow_panels[0], furrow_panels[1]), furrows,
                   runs, report_dir);
  } else {
    const std::string only = " (only " + sources[0].label + " in this suite)";
    auto f = single_panel_figure("Fig. 2  unplug: attractor force" + only);
    viz::draw_field_panel(f->axes(), field_panels[0]);
    fields.caption += only;
    fields = save(*f, fields, runs, report_dir);
    auto g = single_panel_figure("Variance furrow" + only);
    const double top =
        std::max(*furrow_panels[0].prior_variance, furrow_panels[0].variance.values.maxCoeff());
    viz::draw_furrow_panel(g->axes(), furrow_panels[0], {0, top});
    furrows.caption += only;
    furrows = save(*g, furrows, runs, report_dir);
  }
  return {fields, furrows};
}

// A field figure of one run's model with its first evaluation roll-out (Figs. 4, 6, 7).
FigureRecord rollout_field_figure(const PaperSuiteResult& suite, const std::string& key,
                                  const std::string& group, FigureRecord record,
                                  std::unique_ptr<viz::Figure> (*make)(const viz::FieldPanel&),
                                  bool per_loop, std::optional<int> normal_axis,
                                  const std::string& report_dir) {
  const auto run = first_run(suite, key, group);
  if (!run) {
    record.skipped = "no successful " + key + " '" + group + "' run in this suite";
    return record;
  }
  const auto learner = load_run_model(*run);
  if (!learner) {
    record.skipped = run->name() + " saved no model";
    return record;
  }
  const Rollout rollout = evaluation_rollout(*run);
  const View view = view_of({learner.get()}, rollout.position_m, normal_axis);
  viz::FieldPanel panel = field_panel(sample(*learner, view), view.plane.describe());
  add_rollout(panel, rollout, view.plane, "evaluation roll-out");
  if (per_loop && !panel.trajectories.empty()) {
    // One trajectory per loop, split as the runner's consistency metric splits them.
    std::vector<viz::Trajectory> loops;
    for (const Eigen::MatrixXd& loop : experiments::split_loops(panel.trajectories[0].points)) {
      loops.push_back({loop, "loop " + std::to_string(loops.size() + 1), std::nullopt, false});
    }
    if (!loops.empty()) panel.trajectories = loops;
  }
  return save(*make(panel), record, run->name(), report_dir);
}

// Fig. 5: speed against the position along the push, both contact-loss variants.
FigureRecord contact_loss_figure(const PaperSuiteResult& suite, const std::string& report_dir) {
  FigureRecord record{"fig5-contact-loss-speed",
                      "Fig. 5: TCP speed against the position along the push when the box is "
                      "taken away (first evaluation roll-out): variable stiffness with bounded "
                      "attractor vs attractor only.",
                      "", ""};
  std::vector<viz::SpeedProfile> profiles;
  std::optional<double> loss_position;
  std::string runs;
  for (const auto& [group, label] :
       {std::pair<std::string, std::string>{"variable-stiffness-contact-loss",
                                            "variable stiffness, bounded attractor"},
        {"attractor-only-contact-loss", "attractor only, unbounded distance"}}) {
    const auto run = first_run(suite, "B", group);
    if (!run) continue;
    const Rollout r = evaluation_rollout(*run);
    if (r.position_m.rows() < 2) continue;
    Eigen::Vector3d direction =
        (r.position_m.bottomRows<1>() - r.position_m.topRows<1>()).transpose();
    if (!(direction.norm() > 0)) continue;
    direction.normalize();
    const Eigen::VectorXd along = (r.position_m.rowwise() - r.position_m.row(0)) * direction;
    profiles.push_back({label, along, r.velocity_mps.rowwise().norm()});
    runs += (runs.empty() ? "" : ", ") + run->name();
    // Where the box went away: the time the run measured (a removal by push progress has no
    // configured time).
    const auto& metrics = run->record->metrics;
    const auto loss = metrics.find("contact_loss_at_s");
    if (!loss_position && loss != metrics.end() && std::isfinite(loss->second)) {
      const double t_loss = loss->second;
      Eigen::Index i = 0;
      while (i + 1 < r.time_s.size() && r.time_s(i) < t_loss) ++i;
      loss_position = along(i);
    }
  }
  if (profiles.empty()) {
    record.skipped = "no contact-loss roll-outs in this suite";
    return record;
  }
  if (!loss_position) {
    record.skipped = "the contact-loss runs do not say when the box was removed";
    return record;
  }
  return save(*viz::make_contact_loss_speed_figure(profiles, *loss_position), record, runs,
              report_dir);
}

}  // namespace

std::vector<FigureRecord> render_paper_figures(const PaperSuiteResult& suite,
                                               const std::string& report_dir) {
  std::vector<FigureRecord> out = unplug_figures(suite, report_dir);
  out.push_back(rollout_field_figure(
      suite, "B", "variable-stiffness",
      {"fig4-push-box-field",
       "Fig. 4: attractor force field of the box-pushing skill, with the evaluation roll-out "
       "and its stiffness ellipses.",
       "", ""},
      &viz::make_push_box_field_figure, false, std::nullopt, report_dir));
  out.push_back(contact_loss_figure(suite, report_dir));
  out.push_back(rollout_field_figure(
      suite, "C", "free",
      {"fig6-wiping-field",
       "Fig. 6: attractor force field of the wiping skill, with the evaluation roll-out and its "
       "stiffness ellipses.",
       "", ""},
      &viz::make_wiping_field_figure, false, 2, report_dir));  // on the board (z)
  out.push_back(rollout_field_figure(
      suite, "C", "obstacle",
      {"fig7-obstacle-loops",
       "Fig. 7: wiping field after the obstacle correction, with the loops of the evaluation "
       "roll-out.",
       "", ""},
      &viz::make_obstacle_field_figure, true, 2, report_dir));
  return out;
}

}  // namespace ilosa::report
