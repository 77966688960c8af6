#include "engine/trajectory/model_based/detour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/sensing.hpp"
#include "engine/trajectory/flight_feasibility.hpp"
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

// Whether UAV u's targets can meet their CRBs within P_max (the least
// sensing power, model::least_sensing_power) in slot s at position o.
bool sensing_fits(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                  const model::SlotFading& fading, const model::LinkConstants& k, int u,
                  const model::Vec3& o) {
  double power = 0;
  for (std::size_t t = 0; t < nodes.targets.size(); ++t) {
    if (nodes.target_uav[t] != u) continue;
    const model::TargetSensing ts = model::target_sensing(
        model::link_geometry(o, nodes.targets[t]), fading.nlos_echo[t], k.rcs, k.kappa, k.los);
    power += model::least_sensing_power(ts, k.noise_power, p.crb_threshold);
  }
  return power <= p.p_max;
}

// The largest x among 1 and a bisection of (0, 1) in `steps` - 1 steps at
// which `fits(x)` holds (0 if it never does); `fits` is tried in that order.
template <typename Fits>
double largest_feasible(int steps, Fits&& fits) {
  double lo = 0, hi = 1;
  for (int it = 0; it < steps; ++it) {
    const double x = it == 0 ? 1.0 : 0.5 * (lo + hi);
    if (!fits(x)) {
      hi = x;
      continue;
    }
    lo = x;
    if (it == 0) break;
  }
  return lo;
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

// The dwell under a heading bound below pi: `edges` steps of `step` m from
// `target`, each turning by the same angle theta from the previous one (the
// first from the arrival heading `arrival`), theta the largest in magnitude
// within `max_turn` at which one more such turn lines the UAV up for `end`:
// an arc of a circle, so every heading change of the dwell, its entry and
// its exit is |theta|. Returns the dwell's positions after `target`.
std::vector<model::Point2> orbit(model::Point2 target, double arrival, model::Point2 end, int edges,
                                 double step, double max_turn) {
  std::vector<model::Point2> out(edges);
  double exit = std::atan2(end.y - target.y, end.x - target.x);
  for (int pass = 0; pass < 3; ++pass) {
    const double gap = wrap_angle(exit - arrival);
    const double full = 2.0 * std::numbers::pi;
    double theta = 0;
    for (int m = -edges - 2; m <= edges + 2; ++m) {
      const double t = (gap + full * m) / (edges + 1);
      if (std::abs(t) <= max_turn && std::abs(t) > std::abs(theta)) theta = t;
    }
    model::Point2 at = target;
    for (int k = 1; k <= edges; ++k) {
      const double heading = arrival + k * theta;
      at = {at.x + step * std::cos(heading), at.y + step * std::sin(heading)};
      out[k - 1] = at;
    }
    exit = std::atan2(end.y - at.y, end.x - at.x);
  }
  return out;
}

}  // namespace

model::Point2 detour_target(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                            int u) {
  model::Point2 centroid;
  int count = 0;
  for (std::size_t v = 0; v < nodes.users.size(); ++v) {
    if (nodes.user_uav[v] != u) continue;
    centroid.x += nodes.users[v].x;
    centroid.y += nodes.users[v].y;
    ++count;
  }
  if (count == 0) return nearest_on_line(p, {p.start.x, p.start.y});
  return {centroid.x / count, centroid.y / count};
}

model::Trajectory detour(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const std::vector<double>& fractions, double slack, double dwell_step,
                         double dwell_turn) {
  const model::Trajectory line = straight_line(p);
  model::Trajectory out = line;
  const int slots = p.slots;
  const double step = std::max(p.speed_max_3d * p.slot_duration() - slack, 1e-9);
  const model::Point2 s{p.start.x, p.start.y}, e{p.end.x, p.end.y};
  const double ax = e.x - s.x, ay = e.y - s.y, length = std::hypot(ax, ay);
  const model::Point2 axis =
      length > 0 ? model::Point2{ax / length, ay / length} : model::Point2{1, 0};
  for (int u = 0; u < p.uavs; ++u) {
    const double fraction = fractions[u];
    if (fraction == 0) continue;
    model::Point2 target = detour_target(p, nodes, u);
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
    const int edges = slots - back_slots - out_slots;
    const bool circling = dwell_step > 0 && dwell_turn < std::numbers::pi && edges > 0;
    const std::vector<model::Point2> arc =
        circling ? orbit(target, std::atan2(target.y - s.y, target.x - s.x), e, edges, dwell_step,
                         dwell_turn)
                 : std::vector<model::Point2>{};
    const model::Point2 leave = circling ? arc.back() : target;
    model::Path& path = out.uav[u];
    for (int n = 1; n < slots; ++n) {
      model::Point2 o = target;
      if (n < out_slots)
        o = lerp(s, target, static_cast<double>(n) / out_slots);
      else if (n > slots - back_slots)
        o = lerp(leave, e, static_cast<double>(n - (slots - back_slots)) / back_slots);
      else if (circling) {
        if (n > out_slots) o = arc[n - out_slots - 1];
      } else if (dwell_step > 0) {
        const double side = (n - out_slots) % 2 == 0 ? -0.5 : 0.5;
        o = {target.x + side * dwell_step * axis.x, target.y + side * dwell_step * axis.y};
      }
      const model::Vec3& l = line.uav[u][n];
      path[n] = {l.x + fraction * (o.x - l.x), l.y + fraction * (o.y - l.y), l.z};
    }
  }
  return out;
}

DetourStart detour_start(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const std::vector<model::SlotFading>& fading) {
  // The detour flies this much (m) below a_max tau per slot, room for the
  // climb to the straight-line altitude and for the projection.
  constexpr double kSlack = 2.0;
  constexpr int kBisections = 7;
  const model::LinkConstants k = model::link_constants(p);
  const double dwell = p.slot_duration() * model::least_power_speed(p.energy, p.speed_max_3d);
  // Below pi the dwell circles, turning by half the bound: at the bound
  // itself every move of the SCA rounds would break it somewhere.
  const double turn =
      p.heading_change_max >= std::numbers::pi ? std::numbers::pi : 0.5 * p.heading_change_max;
  const model::Trajectory line = straight_line(p);
  // [u][s]: the CRBs of UAV u fit in P_max in slot s on the line.
  std::vector<std::vector<bool>> fits_on_line(p.uavs, std::vector<bool>(p.slots));
  for (int u = 0; u < p.uavs; ++u)
    for (int s = 0; s < p.slots; ++s)
      fits_on_line[u][s] = sensing_fits(p, nodes, fading[s], k, u, line.uav[u][s + 1]);
  const auto feasible = [&](const std::vector<double>& fractions, model::Trajectory& out) {
    out = detour(p, nodes, fractions, kSlack, dwell, turn);
    if (!project_flight(out, p, 500) || !meets_flight_constraints(p, out)) return false;
    for (int u = 0; u < p.uavs; ++u)
      for (int s = 0; s < p.slots; ++s)
        if (fits_on_line[u][s] && !sensing_fits(p, nodes, fading[s], k, u, out.uav[u][s + 1]))
          return false;
    return true;
  };

  DetourStart best;
  best.fractions.assign(p.uavs, 0.0);
  model::Trajectory candidate;
  for (int u = 0; u < p.uavs; ++u) {
    std::vector<double> fractions(p.uavs, 0.0);
    best.fractions[u] = largest_feasible(kBisections, [&](double f) {
      fractions[u] = f;
      return feasible(fractions, candidate);
    });
  }
  // Together at those fractions, else at the largest common multiple of
  // them found (the UAVs meet only through (8h)).
  const double lo = largest_feasible(kBisections, [&](double scale) {
    std::vector<double> fractions = best.fractions;
    for (double& f : fractions) f *= scale;
    if (!feasible(fractions, candidate)) return false;
    best.trajectory = candidate;
    return true;
  });
  for (double& f : best.fractions) f *= lo;
  bool moved = false;
  for (double f : best.fractions) moved = moved || f > 0;
  if (!moved) best = DetourStart{{}, std::vector<double>(p.uavs, 0.0)};
  return best;
}

}  // namespace isac::trajectory
