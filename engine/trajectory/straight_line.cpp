#include "engine/trajectory/straight_line.hpp"

namespace isac::trajectory {

model::Trajectory straight_line(const model::ScenarioParams& p) {
  model::Trajectory t;
  t.uav.resize(p.uavs);
  const int slots = p.slots;
  for (int u = 0; u < p.uavs; ++u) {
    model::Path& path = t.uav[u];
    path.resize(slots + 1);
    const double cruise = model::cruise_altitude(p, u);
    for (int n = 0; n <= slots; ++n) {
      const double f = static_cast<double>(n) / slots;
      path[n] = {p.start.x + f * (p.end.x - p.start.x), p.start.y + f * (p.end.y - p.start.y),
                 cruise};
    }
    path.front() = p.start;
    path.back() = p.end;
  }
  return t;
}

}  // namespace isac::trajectory
