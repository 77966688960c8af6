#pragma once
// The flight constraints (8d)-(8h) and the heading bound as `sca` and its
// detour start enforce them (docs/model.md §6.7): a projection onto the
// convex part, (8e), (8g), (8h), and an exact check of all of them.
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

// Flight energy each UAV may spend: what (8d) leaves after the largest
// communication and sensing energy (P_max in every slot).
double flight_allowance(const model::ScenarioParams& p);

// Moves `t` to a trajectory near it that meets (8e), (8g) and (8h), with the
// step bound tightened and the separation widened by 1e-6 m so that rounding
// never carries it over; o[0] and o[N] never move ((8f)). Cyclic projections
// (at most `sweeps` cycles); false if one of them is still broken.
bool project_flight(model::Trajectory& t, const model::ScenarioParams& p, int sweeps);

// (8e)-(8h) and the heading bound with zero tolerance, and every UAV's
// flight energy within flight_allowance.
bool meets_flight_constraints(const model::ScenarioParams& p, const model::Trajectory& t);

}  // namespace isac::trajectory
