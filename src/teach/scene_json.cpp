#include "teach/scene_json.hpp"

#include "teach/task_props.hpp"

namespace ilosa::teach {
namespace {

const char* shape_kind(control::ShapeKind kind) {
  switch (kind) {
    case control::ShapeKind::kSphere:
      return "sphere";
    case control::ShapeKind::kEllipsoid:
      return "ellipsoid";
    case control::ShapeKind::kBrick:
      return "brick";
  }
  return "";
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json shape_json(const control::ContactShape& s) {
  return {{"kind", shape_kind(s.kind)}, {"size", vec(s.size_m)}, {"pose", pose_json(s.X_BS)}};
}

}  // namespace

nlohmann::json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d p = X.translation();
  return {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
}

nlohmann::json scene_json(const control::SceneContents& scene, const tasks::Task* task) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const control::BodySpec& b : scene.bodies) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const auto& s : b.shapes) shapes.push_back(shape_json(s));
    bodies.push_back({{"name", b.name}, {"fixed", b.fixed}, {"shapes", shapes}});
  }
  nlohmann::json half_spaces = nlohmann::json::array();
  for (const auto& h : scene.half_spaces)
    half_spaces.push_back({{"point", vec(h.p_W)}, {"normal", vec(h.n_W)}});
  nlohmann::json hand = nlohmann::json::array();
  for (const auto& s : scene.hand_shapes) hand.push_back(shape_json(s));
  nlohmann::json out{{"bodies", bodies}, {"half_spaces", half_spaces}, {"hand_shapes", hand}};
  if (task != nullptr) {
    const tasks::TaskIntent intent = task->intent(0);
    nlohmann::json path = nlohmann::json::array();
    for (const auto& w : intent.path) path.push_back(vec(w.p_WE_m));
    out["task"] = task->name();
    out["goal"] = vec(intent.goal_W_m);
    out["goal_tolerance"] = intent.goal_tolerance_m;
    out["path"] = path;
    out["props"] = task_props(*task);
  }
  return out;
}

nlohmann::json LinkPoses::at(const control::Vector7d& q_rad) {
  model_.update(q_rad, control::Vector7d::Zero());
  nlohmann::json out = nlohmann::json::array();
  for (int i = 1; i <= control::kNumJoints; ++i) out.push_back(pose_json(model_.X_W_link(i)));
  out.push_back(pose_json(model_.X_WE()));
  return out;
}

nlohmann::json body_poses_json(const control::SimbodyPanda& robot) {
  nlohmann::json out = nlohmann::json::array();
  const auto n = static_cast<control::BodyId>(robot.scene_contents().bodies.size());
  for (control::BodyId id = 0; id < n; ++id) out.push_back(pose_json(robot.body(id).X_WB));
  return out;
}

}  // namespace ilosa::teach
