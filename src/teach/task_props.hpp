#pragma once
// What a person sees of a task that the simulation models as forces rather than bodies: the
// socket and the plug in the hand (unplug, insert-plug), the board, its target area, the shelf
// and the sponge (wipe-board). Built from the task's parameters, for drawing only.
#include <nlohmann/json.hpp>

#include "tasks/task.hpp"

namespace ilosa::teach {

/// [{"name", "kind": "brick"|"cylinder", "size": half-lengths (brick) or [radius, half-length]
///   (cylinder, along the local z), "pose": [x,y,z,qw,qx,qy,qz], "frame": "world"|"tcp",
///   "color": "#rrggbb"}…]
nlohmann::json task_props(const tasks::Task& task);

}  // namespace ilosa::teach
