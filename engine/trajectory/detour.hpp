#pragma once
// A flight towards each UAV's own users (docs/model.md §6.7, "Detour
// start"): where `sca`'s first trajectory step starts, in place of the
// straight line. Built from the realization's ground nodes, not from the
// job's cluster centres.
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

// Where UAV u's detour heads: the centroid of its users moved `stop_range`
// (m, horizontal) towards the nearest point of the start -> end segment, at
// most to that point; that point of the segment nearest the start if the
// UAV serves no user.
model::Point2 detour_target(const model::ScenarioParams& p, const model::GroundNodes& nodes, int u,
                            double stop_range);

// Every UAV flies from o[0] towards its target at a_max tau per slot (less
// `slack`, m), hovers there, and leaves in time to reach o[N] at a_max tau
// per slot, at its straight-line altitude; the path is then the mixture
// line + fraction (detour - line). A target the slots cannot reach and
// return from is moved towards the line until they can. Meets (8f) and (8g),
// and (8e) where the climb to the straight-line altitude fits in `slack`;
// the caller projects it and checks (8d), (8h) and the heading bound.
model::Trajectory detour(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         double stop_range, double fraction, double slack);

}  // namespace isac::trajectory
