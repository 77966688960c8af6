#include "engine/model/trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "engine/model/geometry.hpp"

namespace isac::model {

std::vector<Vec3> Trajectory::at(int n) const {
  std::vector<Vec3> out;
  out.reserve(uav.size());
  for (const Path& p : uav) out.push_back(p[n]);
  return out;
}

namespace {

// Angle between the horizontal steps a -> b and b -> c; 0 if either is a hover.
double heading_change(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double x1 = b.x - a.x, y1 = b.y - a.y, x2 = c.x - b.x, y2 = c.y - b.y;
  if (std::hypot(x1, y1) <= kMovingStep || std::hypot(x2, y2) <= kMovingStep) return 0.0;
  return std::abs(std::atan2(x1 * y2 - y1 * x2, x1 * x2 + y1 * y2));
}

}  // namespace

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
      if (n > 1)
        v.heading = std::max(
            v.heading, heading_change(path[n - 2], path[n - 1], path[n]) - p.heading_change_max);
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
