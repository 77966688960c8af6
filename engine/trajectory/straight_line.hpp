#pragma once
// The BFWOT trajectory of docs/model.md §6.3: every UAV flies the straight segment
// o_0 -> o_f at constant horizontal speed; UAV u holds altitude
// altitude_min + u * separation_min, climbing there in the first slot and
// descending to o_f in the last.
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

model::Trajectory straight_line(const model::ScenarioParams& p);

}  // namespace isac::trajectory
