#pragma once
// What the page draws, as JSON: the scene once (the task's bodies and their contact shapes,
// half-spaces, hand shapes, the goal and the intended path), then frames (the Panda's link
// poses, the scene bodies' poses) as the robot moves.
#include <nlohmann/json.hpp>

#include "control/panda_model.hpp"
#include "control/robot.hpp"
#include "control/simbody_panda.hpp"
#include "tasks/task.hpp"

namespace ilosa::teach {

/// A pose as [x, y, z, qw, qx, qy, qz].
nlohmann::json pose_json(const Eigen::Isometry3d& X);

/// The scene as built (`task` may be null: then no goal and no path).
nlohmann::json scene_json(const control::SceneContents& scene, const tasks::Task* task);

/// Computes the link poses of the arm from its joints (the nominal model's kinematics).
class LinkPoses {
 public:
  /// Poses of links 1..7, then the TCP: 8 poses, each [x, y, z, qw, qx, qy, qz].
  nlohmann::json at(const control::Vector7d& q_rad);

 private:
  control::PandaModel model_;
};

/// The current poses of the scene bodies, in the order of SceneContents::bodies.
nlohmann::json body_poses_json(const control::SimbodyPanda& robot);

}  // namespace ilosa::teach
