#include "engine/trajectory/detour.hpp"

#include <algorithm>
#include <cmath>

#include "engine/trajectory/straight_line.hpp"

namespace isac::trajectory {
namespace {

model::Point2 lerp(model::Point2 a, model::Point2 b, double f) {
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

double distance(model::Point2 a, model::Point2 b) {
  return std::hypot(b.x - a.x, b.y - a.y);
}

// The point of the start -> end segment nearest to c.
model::Point2 nearest_on_line(const model::ScenarioParams& p, model::Point2 c) {
  const model::Point2 s{p.start.x, p.start.y}, e{p.end.x, p.end.y};
  const double ax = e.x - s.x, ay = e.y - s.y, norm2 = ax * ax + ay * ay;
  if (!(norm2 > 0)) return s;
  const double f = std::clamp(((c.x - s.x) * ax + (c.y - s.y) * ay) / norm2, 0.0, 1.0);
  return lerp(s, e, f);
}

// Slots needed to fly from a to b (horizontally) at `step` m per slot.
int slots_for(model::Point2 a, model::Point2 b, double step) {
  return static_cast<int>(std::ceil(distance(a, b) / step - 1e-12));
}

}  // namespace

model::Point2 detour_target(const model::ScenarioParams& p, const model::GroundNodes& nodes, int u,
                            double stop_range) {
  model::Point2 centroid;
  int count = 0;
  for (std::size_t v = 0; v < nodes.users.size(); ++v) {
    if (nodes.user_uav[v] != u) continue;
    centroid.x += nodes.users[v].x;
    centroid.y += nodes.users[v].y;
    ++count;
  }
  if (count == 0) return nearest_on_line(p, {p.start.x, p.start.y});
  centroid = {centroid.x / count, centroid.y / count};
  const model::Point2 q = nearest_on_line(p, centroid);
  const double gap = distance(centroid, q);
  return gap > stop_range ? lerp(centroid, q, stop_range / gap) : q;
}

model::Trajectory detour(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         double stop_range, double fraction, double slack) {
  const model::Trajectory line = straight_line(p);
  model::Trajectory out = line;
  const int slots = p.slots;
  const double step = std::max(p.speed_max_3d * p.slot_duration() - slack, 1e-9);
  const model::Point2 s{p.start.x, p.start.y}, e{p.end.x, p.end.y};
  for (int u = 0; u < p.uavs; ++u) {
    model::Point2 target = detour_target(p, nodes, u, stop_range);
    const model::Point2 q = nearest_on_line(p, target);
    // Moved towards the line (which the slots always reach) until the
    // flight out and back fits in the horizon.
    if (slots_for(s, target, step) + slots_for(target, e, step) > slots) {
      double lo = 0, hi = 1;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        const model::Point2 t = lerp(q, target, mid);
        (slots_for(s, t, step) + slots_for(t, e, step) <= slots ? lo : hi) = mid;
      }
      target = lerp(q, target, lo);
    }
    const int out_slots = slots_for(s, target, step);
    const int back_slots = slots_for(target, e, step);
    model::Path& path = out.uav[u];
    for (int n = 1; n < slots; ++n) {
      model::Point2 o = target;
      if (n < out_slots)
        o = lerp(s, target, static_cast<double>(n) / out_slots);
      else if (n > slots - back_slots)
        o = lerp(target, e, static_cast<double>(n - (slots - back_slots)) / back_slots);
      const model::Vec3& l = line.uav[u][n];
      path[n] = {l.x + fraction * (o.x - l.x), l.y + fraction * (o.y - l.y), l.z};
    }
  }
  return out;
}

}  // namespace isac::trajectory
