#include "engine/trajectory/learned/uav_env_projection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/model/geometry.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {
namespace {

using model::Vec3;

// Radii are shrunk by this relative margin so that rounding in later distance
// computations can never turn a boundary point into a violation.
constexpr double kMargin = 1e-12;

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 scale(const Vec3& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
double norm(const Vec3& a) {
  return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
}

Vec3 project_ball(const Vec3& x, const Vec3& centre, double radius) {
  const Vec3 d = sub(x, centre);
  const double n = norm(d);
  return n <= radius ? x : add(centre, scale(d, radius / n));
}

// The horizontal directions a step from `from` may take: within `limit` of
// the unit direction (hx, hy) of the previous step, or none (a hover, whose
// horizontal step is at most model::kMovingStep, has no heading).
struct HeadingWedge {
  bool active = false;
  double hx = 0, hy = 0, limit = 0;

  bool contains(const Vec3& from, const Vec3& x) const {
    if (!active) return true;
    const double vx = x.x - from.x, vy = x.y - from.y;
    if (std::hypot(vx, vy) <= model::kMovingStep) return true;
    return std::abs(std::atan2(hx * vy - hy * vx, hx * vx + hy * vy)) <= limit;
  }

  // The nearest point of the wedge (z unchanged): the horizontal offset is
  // projected onto the nearer edge ray, turned slightly inside so that
  // rounding cannot carry the angle over the limit.
  Vec3 project(const Vec3& from, const Vec3& x) const {
    if (contains(from, x)) return x;
    const double vx = x.x - from.x, vy = x.y - from.y;
    const double side = hx * vy - hy * vx >= 0 ? 1.0 : -1.0;
    const double angle = side * limit * (1 - 1e-9);
    const double rx = hx * std::cos(angle) - hy * std::sin(angle);
    const double ry = hx * std::sin(angle) + hy * std::cos(angle);
    const double t = std::max(0.0, vx * rx + vy * ry);
    return {from.x + t * rx, from.y + t * ry, x.z};
  }
};

HeadingWedge heading_wedge(const Vec3* previous, const Vec3& from, const model::ScenarioParams& p) {
  HeadingWedge w;
  if (!previous || !(p.heading_change_max < std::numbers::pi)) return w;
  const double dx = from.x - previous->x, dy = from.y - previous->y;
  const double length = std::hypot(dx, dy);
  if (length <= model::kMovingStep) return w;
  w.active = true;
  w.hx = dx / length;
  w.hy = dy / length;
  w.limit = p.heading_change_max;
  return w;
}

struct FeasibleSet {
  Vec3 from, end;
  double step, reach, z_min, z_max;
  HeadingWedge heading;

  bool contains(const Vec3& x) const {
    return x.z >= z_min && x.z <= z_max && model::distance(x, from) <= step &&
           model::distance(x, end) <= reach && heading.contains(from, x);
  }
};

}  // namespace

bool endpoints_reachable(const model::ScenarioParams& p) {
  return model::distance(p.start, p.end) <=
         p.slots * p.speed_max_3d * p.slot_duration() * (1 - kMargin);
}

void waypoint_to_action(const Vec3& from, const Vec3& to, const model::ScenarioParams& p,
                        float limit, float* action) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double speed = std::hypot(dx, dy) / p.slot_duration();
  const double axis = std::atan2(p.end.y - p.start.y, p.end.x - p.start.x);
  // Heading relative to the axis, wrapped to (-pi, pi].
  const double turn = std::remainder(std::atan2(dy, dx) - axis, 2 * std::numbers::pi);
  const auto box = [limit](double unit_value) {
    return static_cast<float>(std::clamp(2 * unit_value - 1, -double(limit), double(limit)));
  };
  action[0] = box((speed - p.speed_min) / (p.speed_max - p.speed_min));
  action[1] = box(0.5 * (turn / p.heading_max + 1));
  action[2] = box((to.z - p.altitude_min) / (p.altitude_max - p.altitude_min));
}

Vec3 action_to_waypoint(const Vec3& from, const float* action, const model::ScenarioParams& p) {
  const auto unit = [](float a) {
    return 0.5 * (std::clamp(static_cast<double>(a), -1.0, 1.0) + 1.0);
  };
  const double speed = p.speed_min + unit(action[0]) * (p.speed_max - p.speed_min);
  const double heading = (2 * unit(action[1]) - 1) * p.heading_max +
                         std::atan2(p.end.y - p.start.y, p.end.x - p.start.x);
  const double altitude = p.altitude_min + unit(action[2]) * (p.altitude_max - p.altitude_min);
  const double tau = p.slot_duration();
  return {from.x + speed * tau * std::cos(heading), from.y + speed * tau * std::sin(heading),
          altitude};
}

std::vector<double> reach_margins(const model::ScenarioParams& p) {
  std::vector<double> margins(std::max(p.uavs, 0), 0.0);
  if (p.uavs < 2) return margins;
  const double step = p.speed_max_3d * p.slot_duration();
  const double slack = p.slots * step * (1 - kMargin) - model::distance(p.start, p.end);
  const double spacing =
      std::max(0.0, std::min(1.2 * p.separation_min, std::min(step, slack) / (p.uavs - 1)));
  for (int u = 0; u < p.uavs; ++u) margins[u] = u * spacing;
  return margins;
}

Vec3 project_waypoint(const Vec3& from, const Vec3& desired, int slots_left,
                      const model::ScenarioParams& p, const Vec3* previous, double reach_margin) {
  if (slots_left <= 0) return p.end;
  const double step = p.speed_max_3d * p.slot_duration() * (1 - kMargin);
  // The margin applies from two slots out; in the last free slot the
  // UAVs have room to separate (the set is a lens, not a point).
  const double margin = slots_left >= 2 ? std::clamp(reach_margin, 0.0, step) : 0.0;
  const FeasibleSet set{from,
                        p.end,
                        step,
                        slots_left * step - margin,
                        p.altitude_min,
                        p.altitude_max,
                        heading_wedge(previous, from, p)};
  if (set.contains(desired)) return desired;

  // Dykstra's alternating projections onto the slab, the two balls and the
  // heading wedge converge to the Euclidean projection onto their
  // intersection (the wedge is convex for heading_change_max <= pi/2; wider
  // wedges are checked below like any iterate).
  Vec3 x = desired, inc_slab{}, inc_step{}, inc_reach{}, inc_heading{};
  for (int it = 0; it < 200; ++it) {
    const Vec3 before = x;
    Vec3 y = add(x, inc_slab);
    Vec3 z = y;
    z.z = std::clamp(z.z, set.z_min, set.z_max);
    inc_slab = sub(y, z);
    x = z;
    y = add(x, inc_step);
    z = project_ball(y, set.from, set.step);
    inc_step = sub(y, z);
    x = z;
    y = add(x, inc_reach);
    z = project_ball(y, set.end, set.reach);
    inc_reach = sub(y, z);
    x = z;
    if (set.heading.active) {
      y = add(x, inc_heading);
      z = set.heading.project(from, y);
      inc_heading = sub(y, z);
      x = z;
    }
    if (norm(sub(x, before)) < 1e-10) break;
  }
  if (set.contains(x)) return x;

  // Dykstra's iterate may sit a rounding error (or, at a corner of the
  // heading wedge, a slow convergence) outside one of the sets. Move it
  // towards an anchor by the least fraction that makes it feasible: the
  // point one step along the straight line to o_f (feasible up to rounding
  // without a heading bound, because `from` could reach o_f), else, with a
  // heading bound, `from` itself (a hover has no heading) where o_f is still
  // reachable from there.
  const auto towards = [&](const Vec3& anchor) {
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (set.contains(add(x, scale(sub(anchor, x), mid))))
        hi = mid;
      else
        lo = mid;
    }
    return add(x, scale(sub(anchor, x), hi));
  };
  const Vec3 to_end = sub(set.end, from);
  const double d = norm(to_end);
  const Vec3 straight = d <= set.step ? set.end : add(from, scale(to_end, set.step / d));
  const Vec3 result = towards(straight);
  if (set.contains(result)) return result;
  if (!set.heading.active) return straight;
  if (set.contains(from)) {
    const Vec3 near_hover = towards(from);
    return set.contains(near_hover) ? near_hover : from;
  }
  // No point meets the heading bound as well (o_f lies behind the allowed
  // turn): (8e)-(8g) come first.
  return project_waypoint(from, desired, slots_left, p, nullptr, reach_margin);
}

}  // namespace isac::trajectory
