#pragma once
// The learner's view under the TCP for the page: the attractor-force field K_s Δx and the
// attractor GP's variance (the "furrow") on a plane through the TCP, the same fields `ilosa
// field` renders (report::sample_learner_plane). It samples its own copy of the learner, rebuilt
// when the session's model changes, so that sampling never touches the session's learner (whose
// last prediction the control step reuses) and runs without the session's lock.
#include <memory>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "learners/ilosa_learner.hpp"

namespace ilosa::teach {

class FieldSlice {
 public:
  /// Whether the copy is of model `version` (the session view's model_version).
  bool has(long version) const { return learner_ != nullptr && version_ == version; }
  void set_model(const learners::LearnerConfig& config, const learners::LearnerState& state,
                 long version);
  /// The fields on the plane through `tcp` normal to the axis along which the learner's data
  /// spread least, ±kHalfWidthM around the TCP: {"plane", "fixed_axis", "value", "axes",
  /// "u_range", "v_range", "arrows", "force" [[fu, fv] row-major], "samples", "variance"
  /// [row-major], "prior_variance", "data" [[u, v]…]}; null without a model.
  nlohmann::json at(const Eigen::Vector3d& tcp);

  static constexpr double kHalfWidthM = 0.15;

 private:
  std::unique_ptr<learners::IlosaLearner> learner_;
  long version_ = -1;
  int fixed_axis_ = 2;
};

}  // namespace ilosa::teach
