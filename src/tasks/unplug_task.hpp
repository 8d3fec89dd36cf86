#pragma once
// `unplug` (paper, experiment A): the TCP holds a plug seated in a socket in the table and must
// pull it out against the socket's detent, then carry it to a goal.
//
// Physics (a scene force on the hand at the plug, which the gripper holds rigidly at the TCP):
// with s the plug's travel out of its seat along the pull axis a (+z) and r its lateral offset,
//   latched:   F = −k_d s a − c v_a a                     (s of either sign: the detent spring)
//              releases for good once k_d s > F_release (default 30 N at s = 3 mm);
//   released:  F = −k_d s a (s < 0 only: the socket floor), no holding force:
//              the force drops from F_release to 0 (the discontinuity and the recoil);
//   in the socket (s < depth): lateral springs −k_l r − c v_r.
// Success: released and the plug (the TCP) within goal_tolerance_m (3 cm) of the goal.
#include <memory>

#include "tasks/task.hpp"

namespace ilosa::tasks {

/// Parameters (docs/tasks.md lists them with defaults and units); throws ilosa::InvalidInput.
std::unique_ptr<Task> make_unplug_task(const ParameterMap& parameters);

}  // namespace ilosa::tasks
