#include "engine/trajectory/sca_step.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/slot_gradient.hpp"
#include "engine/trajectory/beam_tracker.hpp"
#include "engine/trajectory/detour.hpp"

namespace isac::trajectory {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The projection keeps steps this much (m) below a_max tau, so that its
// rounding never carries a candidate over (8e); and the energy is treated as
// active this much (J) below its allowance.
constexpr double kLengthMargin = 1e-6;
constexpr double kEnergyMargin = 150.0;

// The free coordinates: x, y, H of o_u[n] for n = 1..N-1 ((8f) fixes o[0], o[N]).
struct Layout {
  int uavs = 0, slots = 0;
  int waypoint(int u, int n) const { return (u * (slots - 1) + (n - 1)) * 3; }
  int size() const { return uavs * (slots - 1) * 3; }
  bool free(int n) const { return n >= 1 && n < slots; }
};

// The merit (sum over slots of the rate with the tracked beams) and its
// linearization at one trajectory.
struct Linearization {
  bool feasible = true;
  double merit = 0;
  std::vector<double> gradient;  // [layout.size()]
};

class Merit {
 public:
  Merit(const model::ScenarioParams& p, const model::GroundNodes& nodes,
        const std::vector<model::SlotFading>& fading, const model::Trajectory& reference,
        const std::vector<model::SlotBeams>& beams)
      : p_(p),
        nodes_(nodes),
        fading_(fading),
        beams_(beams),
        tracker_(p, nodes, fading, reference, beams) {}

  Linearization evaluate(const model::Trajectory& trajectory, bool with_gradient,
                         const Layout& layout) const {
    Linearization out;
    if (with_gradient) out.gradient.assign(layout.size(), 0.0);
    for (int s = 0; s < p_.slots; ++s) {
      const int n = s + 1;
      const bool free = layout.free(n);
      const model::SlotRateGradient g = model::slot_rate_gradient(
          trajectory.at(n), nodes_, fading_[s], beams_[s], tracker_.constants(), p_.slot_duration(),
          &tracker_.slot(s), with_gradient && free);
      if (!g.feasible) {
        out.feasible = false;
        return out;
      }
      out.merit += g.sum_rate;
      if (!with_gradient || !free) continue;
      for (int u = 0; u < p_.uavs; ++u) {
        double* d = &out.gradient[layout.waypoint(u, n)];
        d[0] = g.gradient[u].x;
        d[1] = g.gradient[u].y;
        d[2] = g.gradient[u].z;
      }
    }
    return out;
  }

  // The tracked beams of every slot at `trajectory`.
  std::vector<model::SlotBeams> beams_at(const model::Trajectory& trajectory) const {
    return tracker_.beams_at(trajectory);
  }

 private:
  const model::ScenarioParams& p_;
  const model::GroundNodes& nodes_;
  const std::vector<model::SlotFading>& fading_;
  const std::vector<model::SlotBeams>& beams_;
  BeamTracker tracker_;
};

// Flight energy the UAVs may spend: what (8d) leaves after the largest
// communication and sensing energy (P_max in every slot).
double flight_allowance(const model::ScenarioParams& p) {
  return p.energy_budget - p.slots * p.slot_duration() * p.p_max;
}

// Moves a and b towards each other (only the free ones) until |b - a| <= length.
void shorten(model::Vec3& a, bool a_free, model::Vec3& b, bool b_free, double length) {
  const double d = model::distance(a, b);
  if (d <= length || !(a_free || b_free)) return;
  const double excess = d - length;
  const double share = a_free && b_free ? 0.5 * excess : excess;
  const model::Vec3 unit{(b.x - a.x) / d, (b.y - a.y) / d, (b.z - a.z) / d};
  if (a_free) a = {a.x + share * unit.x, a.y + share * unit.y, a.z + share * unit.z};
  if (b_free) b = {b.x - share * unit.x, b.y - share * unit.y, b.z - share * unit.z};
}

// Pushes a and b apart horizontally, half each, until |a - b| >= length. The
// horizontal direction is theirs, or across the start -> end axis when they
// are on one vertical (a to its left); pushing along a vertical could fight
// the altitude limits.
void separate(model::Vec3& a, model::Vec3& b, double length, const model::ScenarioParams& p) {
  const double dz = a.z - b.z;
  const double h = std::hypot(a.x - b.x, a.y - b.y);
  if (h * h + dz * dz >= length * length) return;
  double ux = 0, uy = 0;
  if (h > 1e-9) {
    ux = (a.x - b.x) / h;
    uy = (a.y - b.y) / h;
  } else {
    const double ax = p.end.x - p.start.x, ay = p.end.y - p.start.y;
    const double norm = std::hypot(ax, ay);
    ux = norm > 0 ? -ay / norm : 1.0;
    uy = norm > 0 ? ax / norm : 0.0;
  }
  const double push = 0.5 * (std::sqrt(length * length - dz * dz) - h);
  a = {a.x + push * ux, a.y + push * uy, a.z};
  b = {b.x - push * ux, b.y - push * uy, b.z};
}

// A trajectory near `t` that meets (8e), (8g) and (8h): cyclic projections
// onto the odd steps and the even steps of every path (each a product of
// independent pairs, projected in closed form), the altitude box, and the
// separations, with the step bound tightened by kLengthMargin and the
// separation widened by it. (8f) holds throughout: o[0] and o[N] never move.
// Returns false if the result still breaks one of them after `sweeps` cycles.
bool project_flight(model::Trajectory& t, const model::ScenarioParams& p, int sweeps) {
  const int slots = t.slots();
  const double length = p.speed_max_3d * p.slot_duration() - kLengthMargin;
  const double apart = p.separation_min + kLengthMargin;
  const auto free = [&](int n) { return n >= 1 && n < slots; };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (int n = 1; n < slots; ++n)
      for (int a = 0; a < t.uavs(); ++a)
        for (int b = a + 1; b < t.uavs(); ++b) separate(t.uav[a][n], t.uav[b][n], apart, p);
    for (model::Path& path : t.uav) {
      for (int parity = 1; parity >= 0; --parity)
        for (int n = 2 - parity; n <= slots; n += 2)
          shorten(path[n - 1], free(n - 1), path[n], free(n), length);
      for (int n = 1; n < slots; ++n)
        path[n].z = std::clamp(path[n].z, p.altitude_min, p.altitude_max);
    }
    const model::TrajectoryViolations v = model::trajectory_violations(t, p);
    if (v.speed <= 0 && v.altitude <= 0 && v.separation <= 0) return true;
  }
  return false;
}

// The gradient of each path in the metric |D|^2 + mu |first differences of
// D|^2 (o[0], o[N] fixed): (I + mu T)^{-1} g per UAV and coordinate, T the
// second-difference matrix, solved by the tridiagonal (Thomas) recursion.
// Deformations that are smooth in time change the step lengths, and so the
// flight energy, far less than waypoints moved one by one.
void smooth(std::vector<double>& g, const Layout& layout, double mu) {
  const int m = layout.slots - 1;
  std::vector<double> c(m), d(m);
  for (int u = 0; u < layout.uavs; ++u) {
    for (int axis = 0; axis < 3; ++axis) {
      const auto at = [&](int i) -> double& { return g[layout.waypoint(u, i + 1) + axis]; };
      const double diag = 1.0 + 2.0 * mu, off = -mu;
      double denom = diag;
      c[0] = off / denom;
      d[0] = at(0) / denom;
      for (int i = 1; i < m; ++i) {
        denom = diag - off * c[i - 1];
        c[i] = off / denom;
        d[i] = (at(i) - off * d[i - 1]) / denom;
      }
      at(m - 1) = d[m - 1];
      for (int i = m - 2; i >= 0; --i) at(i) = d[i] - c[i] * at(i + 1);
    }
  }
}

// The largest waypoint move of a direction (m per unit step).
double largest_move(const std::vector<double>& d) {
  double largest = 0;
  for (std::size_t w = 0; w < d.size(); w += 3)
    largest = std::max(largest, std::sqrt(d[w] * d[w] + d[w + 1] * d[w + 1] + d[w + 2] * d[w + 2]));
  return largest;
}

// Limits UAV u's part of the unit direction so that a step of `radius`
// raises its flight energy, to first order, by no more than what is left
// below the allowance less kEnergyMargin (and lowers it when above): the
// linearized (8d) as a half-space, the direction projected onto it in the
// smoothing metric.
void respect_energy(std::vector<double>& direction, const model::Trajectory& t,
                    const model::ScenarioParams& p, const Layout& layout, double radius,
                    double mu) {
  const double target = flight_allowance(p) - kEnergyMargin;
  for (int u = 0; u < p.uavs; ++u) {
    const model::PathEnergyGradient e =
        model::path_energy_gradient(t.uav[u], p.slot_duration(), p.energy);
    std::vector<double> grad(layout.size(), 0.0);
    for (int n = 1; n < p.slots; ++n) {
      double* g = &grad[layout.waypoint(u, n)];
      g[0] = e.gradient[n].x;
      g[1] = e.gradient[n].y;
      g[2] = e.gradient[n].z;
    }
    std::vector<double> smoothed = grad;
    smooth(smoothed, layout, mu);
    double dot = 0, curvature = 0;
    for (int i = 0; i < layout.size(); ++i) {
      dot += direction[i] * grad[i];
      curvature += smoothed[i] * grad[i];
    }
    const double excess = dot - (target - e.value) / radius;
    if (excess <= 0 || !(curvature > 0)) continue;
    for (int i = 0; i < layout.size(); ++i) direction[i] -= (excess / curvature) * smoothed[i];
  }
}

model::Trajectory moved(const model::ScenarioParams& p, const model::Trajectory& t,
                        const std::vector<double>& direction, double radius, const Layout& layout,
                        bool* projected) {
  model::Trajectory out = t;
  for (int u = 0; u < p.uavs; ++u) {
    for (int n = 1; n < p.slots; ++n) {
      const double* d = &direction[layout.waypoint(u, n)];
      model::Vec3& o = out.uav[u][n];
      o = {o.x + radius * d[0], o.y + radius * d[1], o.z + radius * d[2]};
    }
  }
  *projected = project_flight(out, p, 500);
  return out;
}

bool meets_flight_constraints(const model::ScenarioParams& p, const model::Trajectory& t) {
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  if (v.speed > 0 || v.altitude > 0 || v.separation > 0 || v.endpoints > 0 || v.heading > 0)
    return false;
  for (const model::Path& path : t.uav)
    if (model::path_flight_energy(path, p.slot_duration(), p.energy) > flight_allowance(p))
      return false;
  return true;
}

// Replaces out.trajectory and lin by the detour start (trajectory/detour.hpp)
// at the largest fraction, among 1 and a bisection below it, that meets
// (8d)-(8h) and the heading bound after the projection and where the
// tracked beams still meet the CRBs that fitted in P_max; keeps `current`
// if none does.
void start_from_detour(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                       const Merit& merit, const Layout& layout, const ScaSettings& settings,
                       ScaStepResult& out, Linearization& lin) {
  const auto start = Clock::now();
  // The detour flies this much (m) below a_max tau per slot, room for the
  // climb to the straight-line altitude and for the projection.
  constexpr double kSlack = 2.0;
  constexpr int kBisections = 7;
  double lo = 0, hi = 1;
  model::Trajectory found;
  for (int it = 0; it < kBisections; ++it) {
    const double f = it == 0 ? 1.0 : 0.5 * (lo + hi);
    model::Trajectory candidate =
        detour(p, nodes, settings.detour_stop_range * p.altitude_min, f, kSlack);
    if (!project_flight(candidate, p, 500) || !meets_flight_constraints(p, candidate) ||
        !merit.evaluate(candidate, false, layout).feasible) {
      hi = f;
      continue;
    }
    lo = f;
    found = std::move(candidate);
    if (it == 0) break;
  }
  if (!found.uav.empty() && settings.detour_backoff < 1.0) {
    const double f = settings.detour_backoff * lo;
    model::Trajectory candidate =
        detour(p, nodes, settings.detour_stop_range * p.altitude_min, f, kSlack);
    if (project_flight(candidate, p, 500) && meets_flight_constraints(p, candidate) &&
        merit.evaluate(candidate, false, layout).feasible) {
      lo = f;
      found = std::move(candidate);
    }
  }
  if (!found.uav.empty()) {
    out.detour_fraction = lo;
    out.trajectory = std::move(found);
    lin = merit.evaluate(out.trajectory, true, layout);
    out.merit_detour = out.merit_end = lin.merit;
  }
  out.timing.merit_s += seconds_since(start);
}

}  // namespace

ScaSettings sca_settings(const model::ScenarioParams& p) {
  ScaSettings s;
  s.initial_radius = p.speed_max_3d * p.slot_duration();
  return s;
}

ScaStepResult sca_step(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                       const std::vector<model::SlotFading>& fading,
                       const model::Trajectory& current, const std::vector<model::SlotBeams>& beams,
                       const ScaSettings& settings) {
  const Layout layout{p.uavs, p.slots};
  ScaStepResult out;
  out.trajectory = current;
  auto start = Clock::now();
  const Merit merit(p, nodes, fading, current, beams);
  Linearization lin = merit.evaluate(current, true, layout);
  out.timing.merit_s += seconds_since(start);
  out.merit_start = out.merit_end = lin.merit;
  if (!lin.feasible || layout.size() == 0) return out;
  if (settings.detour_start) start_from_detour(p, nodes, merit, layout, settings, out, lin);

  double radius = settings.initial_radius;
  const double radius_max = 4.0 * p.speed_max_3d * p.slot_duration();
  for (int it = 0; it < settings.iterations && radius >= settings.min_radius; ++it) {
    start = Clock::now();
    std::vector<double> direction = lin.gradient;
    smooth(direction, layout, settings.smoothing);
    const double largest = largest_move(direction);
    if (!(largest > 0)) break;
    for (double& d : direction) d /= largest;
    respect_energy(direction, out.trajectory, p, layout, radius, settings.smoothing);
    bool projected = false;
    const model::Trajectory candidate =
        moved(p, out.trajectory, direction, radius, layout, &projected);
    out.timing.projection_s += seconds_since(start);
    ++out.subproblems;
    start = Clock::now();
    double predicted = 0;
    for (int u = 0; u < p.uavs; ++u) {
      for (int n = 1; n < p.slots; ++n) {
        const double* g = &lin.gradient[layout.waypoint(u, n)];
        const model::Vec3 &a = candidate.uav[u][n], &b = out.trajectory.uav[u][n];
        predicted += g[0] * (a.x - b.x) + g[1] * (a.y - b.y) + g[2] * (a.z - b.z);
      }
    }
    bool kept = false;
    double gain = 0;
    if (projected && predicted > 0 && meets_flight_constraints(p, candidate)) {
      const Linearization value = merit.evaluate(candidate, false, layout);
      gain = value.merit - lin.merit;
      kept = value.feasible && gain > 0;
    }
    if (!kept) {
      out.timing.merit_s += seconds_since(start);
      radius *= 0.5;
      continue;
    }
    ++out.kept;
    if (gain >= 0.75 * predicted) radius = std::min(2.0 * radius, radius_max);
    out.trajectory = candidate;
    lin = merit.evaluate(out.trajectory, true, layout);
    out.timing.merit_s += seconds_since(start);
    out.merit_end = lin.merit;
    if (gain < settings.tolerance * std::abs(lin.merit)) break;
  }
  out.beams = merit.beams_at(out.trajectory);
  return out;
}

}  // namespace isac::trajectory
