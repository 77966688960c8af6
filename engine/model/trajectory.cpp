#include "engine/model/trajectory.hpp"

#include <algorithm>

#include "engine/model/geometry.hpp"

namespace isac::model {

std::vector<Vec3> Trajectory::at(int n) const {
  std::vector<Vec3> out;
  out.reserve(uav.size());
  for (const Path& p : uav) out.push_back(p[n]);
  return out;
}

TrajectoryViolations trajectory_violations(const Trajectory& t, const ScenarioParams& p) {
  TrajectoryViolations v;
  const double step_max = p.speed_max_3d * p.slot_duration();
  const int slots = t.slots();
  for (const Path& path : t.uav) {
    v.endpoints =
        std::max({v.endpoints, distance(path.front(), p.start), distance(path.back(), p.end)});
    for (int n = 0; n <= slots; ++n) {
      v.altitude = std::max({v.altitude, p.altitude_min - path[n].z, path[n].z - p.altitude_max});
      if (n > 0) v.speed = std::max(v.speed, distance(path[n], path[n - 1]) - step_max);
    }
  }
  for (int n = 1; n < slots; ++n) {
    for (int a = 0; a < t.uavs(); ++a) {
      for (int b = a + 1; b < t.uavs(); ++b) {
        v.separation =
            std::max(v.separation, p.separation_min - distance(t.uav[a][n], t.uav[b][n]));
      }
    }
  }
  return v;
}

double cruise_altitude(const ScenarioParams& p, int u) {
  return p.altitude_min + u * p.separation_min;
}

}  // namespace isac::model
