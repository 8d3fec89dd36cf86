#pragma once
// Bookkeeping of the wipe-board task: which cells of the target area the pad wiped in each loop
// of a periodic motion, and the TCP path of each loop for the consistency metric.
//
// A turn is one pass around the target area's centre (the board's loop centre, not the motion's
// own): the phase is the angle of the pad's centre about it (unwrapped), counted from the first
// moment the pad presses with at least F_min inside the area; turn k ends when the phase has
// advanced by 2π (k + 1) in either direction. A turn is a task loop when the pad pressed with
// at least F_min for at least min_pressing_fraction (90 %) of its samples: a turn mostly in the
// air wipes nothing. A cell is wiped in a loop when, at some sample of that loop, the pad
// pressed with a normal force ≥ F_min and the cell's centre lay under the pad (within its
// radius); a loop is wiped when it is a task loop and every cell was wiped in it.
// Each finished turn keeps its TCP path resampled at equally spaced phases, so that two loops
// compare point by point: consistency = the largest RMSE between any two wiped loops (the
// paper's definition, experiment C, on loops that did the task).
#include <vector>

#include "tasks/wipe_board_contact.hpp"

namespace ilosa::tasks {

/// The target area: a rectangle on the board divided into square cells.
struct WipeArea {
  Eigen::Vector2d center_xy_m = Eigen::Vector2d(0.45, 0.0);
  Eigen::Vector2d half_size_m = Eigen::Vector2d(0.06, 0.03);
  double cell_size_m = 0.02;
  /// Cells per axis: ⌈2 half_size / cell_size⌉ (the last row/column may be narrower).
  int cells_x() const;
  int cells_y() const;
  int cell_count() const { return cells_x() * cells_y(); }
  /// Centre of cell (ix, iy), within the area.
  Eigen::Vector2d cell_center(int ix, int iy) const;
  bool contains(const Eigen::Vector2d& p_xy) const;
};

struct WipeLoop {
  double start_s = 0.0;
  double end_s = 0.0;
  int cells_wiped = 0;
  int cells_total = 0;
  bool task_loop = false;  ///< pressing_fraction >= min_pressing_fraction
  bool wiped = false;      ///< a task loop in which every cell was wiped
  double max_normal_force_n = 0.0;
  double mean_normal_force_n = 0.0;  ///< over time: every sample, 0 where the pad is lifted
  double contact_fraction = 0.0;     ///< samples touching the board / samples
  double pressing_fraction = 0.0;    ///< samples pressing with >= F_min / samples
  /// TCP positions (m, W) at phases 2π j / phase_samples of the loop.
  std::vector<Eigen::Vector3d> path_by_phase_m;
};

class WipeLoopTracker {
 public:
  struct Options {
    WipeArea area;
    double min_force_n = 5.0;
    double pad_radius_m = 0.03;
    int phase_samples = 72;              ///< resampling of each loop's path (every 5°)
    double min_pressing_fraction = 0.9;  ///< of a turn's samples, for a task loop
  };
  explicit WipeLoopTracker(const Options& options);

  void reset();
  /// One observation, in increasing time (the policy rate is plenty at wiping speeds).
  void add(double t_s, const Eigen::Vector3d& p_WE, const PadContact& contact);

  bool started() const { return started_; }
  /// Finished turns about the area's centre, in order (task loops or not).
  const std::vector<WipeLoop>& loops() const { return loops_; }
  int task_loops() const;
  int wiped_loops() const;
  /// Phase advanced since the start (rad, ≥ 0), and the loop in progress.
  double phase_progress_rad() const;
  /// Cells wiped so far in the loop in progress / all cells.
  double current_coverage() const;
  /// Largest RMSE (m) between the resampled paths of any two wiped loops; NaN with fewer than
  /// two (nothing to compare).
  double consistency_m() const;
  const Options& options() const { return options_; }

 private:
  struct Sample {
    double t_s;
    double phase;  // phase advanced since the start (signed as the motion's direction)
    Eigen::Vector3d p_WE;
  };
  void mark_cells(const Eigen::Vector3d& p_W_contact);
  void finish_loop(double end_s);

  Options options_;
  bool started_ = false;
  double start_angle_ = 0.0;
  double last_angle_ = 0.0;
  double unwrapped_ = 0.0;  // signed angle advanced since the start
  double loop_start_s_ = 0.0;
  std::vector<Sample> samples_;  // of the loop in progress (and the last one of the previous)
  std::vector<char> wiped_cells_;
  int samples_in_loop_ = 0;
  int contact_samples_ = 0;
  int pressing_samples_ = 0;
  double force_sum_ = 0.0;
  double force_max_ = 0.0;
  std::vector<WipeLoop> loops_;
};

/// Cells of the area whose centres come within pad_radius_m of a point of the path (pad centres
/// in W; only x and y count): whether a motion along it can wipe the area at all.
int cells_covered_by_path(const WipeArea& area, const std::vector<Eigen::Vector3d>& pad_path_W,
                          double pad_radius_m);

/// RMSE between two equally resampled paths (m).
double path_rmse_m(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

}  // namespace ilosa::tasks
