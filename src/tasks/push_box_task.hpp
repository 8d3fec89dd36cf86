#pragma once
// `push-box` (paper, experiment B): a box rests on a table (Simbody contact: a half-space with
// a brick, Hunt–Crossley with Stribeck friction) and the TCP pushes it along +y to a goal
// region. Simbody has no sphere–brick contact, so the pusher (a sphere on a stick held in the
// gripper, pusher_offset_m below the TCP) touches the box through a scene force: a
// spring-damper on the sphere's penetration into the box with regularised Coulomb friction,
// equal and opposite on hand and box. Every other sphere of the arm collides with the box too
// (SimbodyPanda::add_body_box): the hand's housing is as solid as the pusher.
//
// The contact-loss variant (remove_box_at_s ≥ 0): at that episode time the box is moved off to
// a parking place on the table out of the robot's reach, so the push meets nothing (the
// paper removes the box by hand mid-push).
//
// Success: without removal, the box centre within goal_tolerance_m of the goal in the table
// plane. With removal, the TCP came to rest without running on past the path's end by more
// than goal_tolerance_m (the robot did not run away when the resistance vanished).
#include <memory>

#include "tasks/task.hpp"

namespace ilosa::tasks {

/// Parameters (docs/tasks.md lists them with defaults and units); throws ilosa::InvalidInput.
std::unique_ptr<Task> make_push_box_task(const ParameterMap& parameters);

}  // namespace ilosa::tasks
