#pragma once
// A flight towards each UAV's own users (docs/model.md §6.7, "Detour
// round"): the trajectory of `sca`'s first BCD round, in place of a step
// from the straight line. Built from the realization's ground nodes, not
// from the job's cluster centres.
#include <vector>

#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

// Where UAV u's detour dwells: the centroid of its users; the point of the
// start -> end segment nearest the start if the UAV serves no user.
model::Point2 detour_target(const model::ScenarioParams& p, const model::GroundNodes& nodes, int u);

// Every UAV flies from o[0] towards its target at a_max tau per slot (less
// `slack`, m), dwells there, and leaves in time to reach o[N] at a_max tau
// per slot, at its straight-line altitude; UAV u's path is then the mixture
// line + fractions[u] (detour - line). The dwell moves by `dwell_step` m
// per slot (0: it hovers): at the least-power speed that costs less energy
// than a hover. With `dwell_turn` pi it goes back and forth along the
// start -> end axis; below pi it circles on an arc whose every heading
// change, entry and exit included, is at most `dwell_turn`. A target the
// slots cannot reach and return from is moved towards the line until they
// can. Meets (8f) and (8g), and (8e) where the climb to the straight-line
// altitude fits in `slack`; the caller projects it and checks (8d), (8h)
// and the heading bound.
model::Trajectory detour(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const std::vector<double>& fractions, double slack, double dwell_step,
                         double dwell_turn);

struct DetourStart {
  model::Trajectory trajectory;   // empty when no UAV can leave the line
  std::vector<double> fractions;  // [U] of each UAV's detour
};

// The detour round's trajectory: for each UAV (the others on the line) the
// largest fraction, among 1 and a bisection below it, at which the
// projected flight meets (8d)-(8h) and the heading bound
// (flight_feasibility.hpp) and the UAV's targets can meet their CRBs within
// P_max in every slot where they could on the line
// (model::least_sensing_power); then all UAVs at those fractions where that
// passes the same checks, else at a smaller common multiple of them. The
// dwell moves at the least-power speed: back and forth while
// heading_change_max allows reversals, else circling with turns of half of
// it.
DetourStart detour_start(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const std::vector<model::SlotFading>& fading);

}  // namespace isac::trajectory
