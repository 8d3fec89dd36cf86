#include "experiments/timeseries.hpp"

#include <algorithm>

#include "common/errors.hpp"

namespace ilosa::experiments {
namespace {

std::size_t column_of(const std::string& name) {
  const auto& c = timeseries_columns();
  const auto it = std::find(c.begin(), c.end(), name);
  ILOSA_DEMAND(it != c.end());
  return static_cast<std::size_t>(it - c.begin());
}

}  // namespace

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> columns = {
      "phase",    "episode", "t",  "q1", "q2",   "q3", "q4", "q5", "q6", "q7", "x",
      "y",        "z",       "vx", "vy", "vz",   "ax", "ay", "az", "kx", "ky", "kz",
      "variance", "ux",      "uy", "uz", "goal", "fx", "fy", "fz", "dx", "dy", "dz"};
  return columns;
}

void TimeseriesRecorder::add(const TimeseriesRow& r) {
  values_.push_back(static_cast<double>(r.phase));
  values_.push_back(r.episode);
  values_.push_back(r.time_s);
  for (int i = 0; i < 7; ++i) values_.push_back(r.q_rad(i));
  for (const Eigen::Vector3d* v : {&r.p_WE_m, &r.v_WE_mps, &r.attractor_m, &r.stiffness_n_per_m})
    for (int i = 0; i < 3; ++i) values_.push_back((*v)(i));
  values_.push_back(r.variance);
  for (int i = 0; i < 3; ++i) values_.push_back(r.input(i));
  values_.push_back(r.goal ? 1 : 0);
  for (const Eigen::Vector3d* v : {&r.contact_force_n, &r.disturbance_n})
    for (int i = 0; i < 3; ++i) values_.push_back((*v)(i));
}

Eigen::Index TimeseriesRecorder::rows() const {
  return static_cast<Eigen::Index>(values_.size() / timeseries_columns().size());
}

CsvTable TimeseriesRecorder::table() const {
  const auto cols = static_cast<Eigen::Index>(timeseries_columns().size());
  Eigen::MatrixXd m =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values_.data(), rows(), cols);
  return CsvTable(timeseries_columns(), m);
}

std::pair<Eigen::Index, Eigen::Index> TimeseriesRecorder::range(Phase phase, int episode) const {
  const std::size_t width = timeseries_columns().size();
  Eigen::Index first = -1, last = -1;
  for (Eigen::Index i = 0; i < rows(); ++i) {
    const bool match = values_[static_cast<std::size_t>(i) * width] == static_cast<double>(phase) &&
                       values_[static_cast<std::size_t>(i) * width + 1] == episode;
    if (match && first < 0) first = i;
    if (match) last = i + 1;
  }
  if (first < 0) return {0, 0};
  return {first, last};
}

Eigen::VectorXd TimeseriesRecorder::column(const std::string& name, Eigen::Index first,
                                           Eigen::Index last) const {
  return columns({name}, first, last).col(0);
}

Eigen::MatrixXd TimeseriesRecorder::columns(const std::vector<std::string>& names,
                                            Eigen::Index first, Eigen::Index last) const {
  ILOSA_DEMAND(first >= 0 && first <= last && last <= rows());
  const std::size_t width = timeseries_columns().size();
  Eigen::MatrixXd out(last - first, static_cast<Eigen::Index>(names.size()));
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::size_t j = column_of(names[c]);
    for (Eigen::Index i = first; i < last; ++i)
      out(i - first, static_cast<Eigen::Index>(c)) =
          values_[static_cast<std::size_t>(i) * width + j];
  }
  return out;
}

}  // namespace ilosa::experiments
