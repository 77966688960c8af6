#pragma once
// A 12-slot, two-users-per-UAV scenario with the clusters close to the
// line, small enough for the fast suite and one in which trajectories pay.
#include "engine/model/params.hpp"

namespace isac::test {

inline model::ScenarioParams small_clustered_params() {
  model::ScenarioParams p;
  p.slots = 12;
  p.horizon = 12;
  p.end = {120, 250, 150};
  p.cluster_centres = {{40, 150}, {60, 350}, {90, 150}};
  p.users_per_uav = {2, 2, 2};
  p.targets_per_uav = {1, 1, 1};
  p.crb_threshold = 5e-6;
  return p;
}

}  // namespace isac::test
