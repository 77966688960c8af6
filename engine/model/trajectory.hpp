#pragma once
// Trajectories o_u[0..N] of all UAVs and the constraints (8e)-(8h) on them.
#include <vector>

#include "engine/model/params.hpp"

namespace isac::model {

using Path = std::vector<Vec3>;  // o[0..N] of one UAV

struct Trajectory {
  std::vector<Path> uav;  // [U][N+1]

  int uavs() const { return static_cast<int>(uav.size()); }
  int slots() const { return uav.empty() ? 0 : static_cast<int>(uav[0].size()) - 1; }
  // Positions of every UAV at slot n.
  std::vector<Vec3> at(int n) const;
};

// Largest violation of each trajectory constraint, in metres, 0 when met.
struct TrajectoryViolations {
  double speed = 0;       // (8e) step length beyond speed_max_3d * tau
  double altitude = 0;    // (8g) distance outside [altitude_min, altitude_max]
  double separation = 0;  // (8h) d_min minus the closest distance, slots 1..N-1
  double endpoints = 0;   // (8f) distance of o[0] from start and of o[N] from end
};

TrajectoryViolations trajectory_violations(const Trajectory& t, const ScenarioParams& p);

// The altitude UAV u (0-based) of the straight-line baseline holds between its
// first and last slot: altitude_min + u * separation_min, so that the UAVs of
// one plan stay d_min apart (docs/model.md §6.3). The baseline and the checks that refuse
// settings where it cannot fly both use it.
double cruise_altitude(const ScenarioParams& p, int u);

}  // namespace isac::model
