#include "teach/field_slice.hpp"

#include "report/learner_plane.hpp"

namespace ilosa::teach {
namespace {

constexpr int kArrows = 11;
constexpr int kSamples = 24;

}  // namespace

void FieldSlice::set_model(const learners::LearnerConfig& config,
                           const learners::LearnerState& state, long version) {
  learner_ = std::make_unique<learners::IlosaLearner>(config, state);
  version_ = version;
  fixed_axis_ = report::plane_of_least_spread(state.positions_m).fixed_axis;
}

nlohmann::json FieldSlice::at(const Eigen::Vector3d& tcp) {
  if (!learner_) return nullptr;
  report::PlaneSection plane;
  plane.fixed_axis = fixed_axis_;
  plane.axes = fixed_axis_ == 0   ? std::array<int, 2>{1, 2}
               : fixed_axis_ == 1 ? std::array<int, 2>{0, 2}
                                  : std::array<int, 2>{0, 1};
  plane.value_m = tcp(fixed_axis_);
  report::PlaneWindow window;
  window.u = {tcp(plane.axes[0]) - kHalfWidthM, tcp(plane.axes[0]) + kHalfWidthM};
  window.v = {tcp(plane.axes[1]) - kHalfWidthM, tcp(plane.axes[1]) + kHalfWidthM};
  report::PlaneSampling sampling;
  sampling.arrows = kArrows;
  sampling.samples = kSamples;
  const report::LearnerPlaneFields f =
      report::sample_learner_plane(*learner_, plane, window, sampling);
  nlohmann::json force = nlohmann::json::array();
  for (Eigen::Index r = 0; r < f.force.u.rows(); ++r)
    for (Eigen::Index c = 0; c < f.force.u.cols(); ++c)
      force.push_back({f.force.u(r, c), f.force.v(r, c)});
  nlohmann::json variance = nlohmann::json::array();
  for (Eigen::Index r = 0; r < f.variance.values.rows(); ++r)
    for (Eigen::Index c = 0; c < f.variance.values.cols(); ++c)
      variance.push_back(f.variance.values(r, c));
  nlohmann::json data = nlohmann::json::array();
  for (Eigen::Index i = 0; i < f.data.rows(); ++i) data.push_back({f.data(i, 0), f.data(i, 1)});
  return {{"plane", plane.describe()},
          {"fixed_axis", plane.fixed_axis},
          {"value", plane.value_m},
          {"axes", {plane.axes[0], plane.axes[1]}},
          {"u_range", {window.u.min, window.u.max}},
          {"v_range", {window.v.min, window.v.max}},
          {"arrows", kArrows},
          {"force", force},
          {"samples", kSamples},
          {"variance", variance},
          {"prior_variance", f.prior_variance},
          {"data", data}};
}

}  // namespace ilosa::teach
