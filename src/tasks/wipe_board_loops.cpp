#include "tasks/wipe_board_loops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/errors.hpp"
#include "common/math_constants.hpp"

namespace ilosa::tasks {
namespace {

constexpr double kTwoPi = 2 * kPi;

int cells_along(double half_size_m, double cell_size_m) {
  // A tiny tolerance so that 0.12 / 0.02 counts 6 cells, not 7.
  return std::max(1, static_cast<int>(std::ceil(2.0 * half_size_m / cell_size_m - 1e-9)));
}

}  // namespace

int WipeArea::cells_x() const { return cells_along(half_size_m.x(), cell_size_m); }
int WipeArea::cells_y() const { return cells_along(half_size_m.y(), cell_size_m); }

Eigen::Vector2d WipeArea::cell_center(int ix, int iy) const {
  ILOSA_DEMAND(ix >= 0 && ix < cells_x() && iy >= 0 && iy < cells_y());
  const Eigen::Vector2d lo = center_xy_m - half_size_m;
  const Eigen::Vector2d hi = center_xy_m + half_size_m;
  // The centre of the (possibly narrower) cell clipped to the area.
  const double x0 = lo.x() + ix * cell_size_m, x1 = std::min(hi.x(), x0 + cell_size_m);
  const double y0 = lo.y() + iy * cell_size_m, y1 = std::min(hi.y(), y0 + cell_size_m);
  return Eigen::Vector2d(0.5 * (x0 + x1), 0.5 * (y0 + y1));
}

bool WipeArea::contains(const Eigen::Vector2d& p_xy) const {
  const Eigen::Vector2d d = (p_xy - center_xy_m).cwiseAbs();
  return d.x() <= half_size_m.x() && d.y() <= half_size_m.y();
}

WipeLoopTracker::WipeLoopTracker(const Options& options) : options_(options) {
  ILOSA_DEMAND(options_.phase_samples >= 4 && options_.area.cell_size_m > 0.0);
  reset();
}

void WipeLoopTracker::reset() {
  started_ = false;
  unwrapped_ = 0.0;
  samples_.clear();
  loops_.clear();
  wiped_cells_.assign(static_cast<std::size_t>(options_.area.cell_count()), 0);
  samples_in_loop_ = contact_samples_ = pressing_samples_ = 0;
  force_sum_ = force_max_ = 0.0;
}

void WipeLoopTracker::mark_cells(const Eigen::Vector3d& p_W_contact) {
  const WipeArea& area = options_.area;
  const double r2 = options_.pad_radius_m * options_.pad_radius_m;
  for (int ix = 0; ix < area.cells_x(); ++ix) {
    for (int iy = 0; iy < area.cells_y(); ++iy) {
      if ((area.cell_center(ix, iy) - p_W_contact.head<2>()).squaredNorm() <= r2) {
        wiped_cells_[static_cast<std::size_t>(ix * area.cells_y() + iy)] = 1;
      }
    }
  }
}

void WipeLoopTracker::add(double t_s, const Eigen::Vector3d& p_WE, const PadContact& contact) {
  const Eigen::Vector2d d = contact.p_W_pad.head<2>() - options_.area.center_xy_m;
  const double angle = std::atan2(d.y(), d.x());
  const bool pressing = contact.normal_force_n >= options_.min_force_n;
  if (!started_) {
    if (!pressing || !options_.area.contains(contact.p_W_pad.head<2>())) return;
    started_ = true;
    start_angle_ = last_angle_ = angle;
    loop_start_s_ = t_s;
  }
  double step = angle - last_angle_;  // unwrap: the phase moves less than π per sample
  if (step > kTwoPi / 2) step -= kTwoPi;
  if (step < -kTwoPi / 2) step += kTwoPi;
  unwrapped_ += step;
  last_angle_ = angle;
  samples_.push_back(Sample{t_s, unwrapped_, p_WE});
  ++samples_in_loop_;
  force_sum_ += contact.normal_force_n;  // 0 while lifted: the mean is over time
  if (contact.in_contact) {
    ++contact_samples_;
    force_max_ = std::max(force_max_, contact.normal_force_n);
  }
  if (pressing) {
    ++pressing_samples_;
    mark_cells(contact.p_W_contact);
  }
  const double loops_done = static_cast<double>(loops_.size());
  if (std::abs(unwrapped_) >= kTwoPi * (loops_done + 1.0)) finish_loop(t_s);
}

void WipeLoopTracker::finish_loop(double end_s) {
  const double direction = unwrapped_ >= 0.0 ? 1.0 : -1.0;
  const double phase0 = kTwoPi * static_cast<double>(loops_.size());
  WipeLoop loop;
  loop.start_s = loop_start_s_;
  loop.end_s = end_s;
  loop.cells_total = options_.area.cell_count();
  loop.cells_wiped = static_cast<int>(std::count(wiped_cells_.begin(), wiped_cells_.end(), 1));
  loop.max_normal_force_n = force_max_;
  const double samples = std::max(1, samples_in_loop_);
  loop.mean_normal_force_n = force_sum_ / samples;
  loop.contact_fraction = contact_samples_ / samples;
  loop.pressing_fraction = pressing_samples_ / samples;
  loop.task_loop = loop.pressing_fraction >= options_.min_pressing_fraction;
  loop.wiped = loop.task_loop && loop.cells_wiped == loop.cells_total;
  // Resample by phase: for each target phase, the first segment whose phases bracket it.
  const int n = options_.phase_samples;
  loop.path_by_phase_m.reserve(static_cast<std::size_t>(n));
  std::size_t segment = 0;
  for (int j = 0; j < n; ++j) {
    const double target = phase0 + kTwoPi * j / n;
    Eigen::Vector3d p = samples_.front().p_WE;
    for (std::size_t i = segment; i + 1 < samples_.size(); ++i) {
      const double s0 = direction * samples_[i].phase, s1 = direction * samples_[i + 1].phase;
      if ((s0 <= target && target <= s1) || (s1 <= target && target <= s0)) {
        const double w = s1 != s0 ? (target - s0) / (s1 - s0) : 0.0;
        p = (1.0 - w) * samples_[i].p_WE + w * samples_[i + 1].p_WE;
        segment = i;
        break;
      }
    }
    loop.path_by_phase_m.push_back(p);
  }
  loops_.push_back(std::move(loop));
  // The next loop starts here; keep the two samples that bracket its start phase.
  samples_.erase(
      samples_.begin(),
      samples_.end() - std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(samples_.size())));
  std::fill(wiped_cells_.begin(), wiped_cells_.end(), 0);
  samples_in_loop_ = contact_samples_ = pressing_samples_ = 0;
  force_sum_ = force_max_ = 0.0;
  loop_start_s_ = end_s;
}

int WipeLoopTracker::task_loops() const {
  return static_cast<int>(
      std::count_if(loops_.begin(), loops_.end(), [](const WipeLoop& l) { return l.task_loop; }));
}

int WipeLoopTracker::wiped_loops() const {
  return static_cast<int>(
      std::count_if(loops_.begin(), loops_.end(), [](const WipeLoop& l) { return l.wiped; }));
}

double WipeLoopTracker::phase_progress_rad() const { return std::abs(unwrapped_); }

double WipeLoopTracker::current_coverage() const {
  if (wiped_cells_.empty()) return 0.0;
  return static_cast<double>(std::count(wiped_cells_.begin(), wiped_cells_.end(), 1)) /
         static_cast<double>(wiped_cells_.size());
}

double WipeLoopTracker::consistency_m() const {
  double worst = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t a = 0; a < loops_.size(); ++a) {
    for (std::size_t b = a + 1; b < loops_.size(); ++b) {
      if (!loops_[a].wiped || !loops_[b].wiped) continue;
      const double rmse = path_rmse_m(loops_[a].path_by_phase_m, loops_[b].path_by_phase_m);
      worst = std::isnan(worst) ? rmse : std::max(worst, rmse);
    }
  }
  return worst;
}

int cells_covered_by_path(const WipeArea& area, const std::vector<Eigen::Vector3d>& pad_path_W,
                          double pad_radius_m) {
  int covered = 0;
  const double r2 = pad_radius_m * pad_radius_m;
  for (int ix = 0; ix < area.cells_x(); ++ix) {
    for (int iy = 0; iy < area.cells_y(); ++iy) {
      const Eigen::Vector2d c = area.cell_center(ix, iy);
      const bool hit = std::any_of(
          pad_path_W.begin(), pad_path_W.end(),
          [&](const Eigen::Vector3d& p) { return (p.head<2>() - c).squaredNorm() <= r2; });
      covered += hit ? 1 : 0;
    }
  }
  return covered;
}

double path_rmse_m(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  ILOSA_DEMAND(a.size() == b.size() && !a.empty());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace ilosa::tasks
