#pragma once
// Replays a recorded event stream through the §4 loop: per event, command() at x, then
// correct() with the event's input. Rows hold the values sent to the robot at that step
// (computed before the update takes effect); n_data and modified are after the update.
//
// Events: columns `t,x,y,z,ux,uy,uz,goal` (s, m, input in [−1, 1], goal 0/1).
// Output: columns `t,ax,ay,az,kx,ky,kz,var,fx,fy,fz,n_data,modified` (attractor distance after
// §8, stiffness after Eq. 7, noisy variance, stabilising force, database size, 0/1).
#include "common/csv_table.hpp"
#include "learners/ilosa_learner.hpp"

namespace ilosa::learners {

/// Runs the stream; the robot's orientation is taken to follow the commanded one, starting from
/// that of the first database sample. Throws InvalidInput for a missing column or a bad value.
CsvTable replay_events(IlosaLearner& learner, const CsvTable& events);

}  // namespace ilosa::learners
