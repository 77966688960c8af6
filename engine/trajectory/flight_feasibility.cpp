#include "engine/trajectory/flight_feasibility.hpp"

#include <algorithm>
#include <cmath>

#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"

namespace isac::trajectory {
namespace {

constexpr double kLengthMargin = 1e-6;  // m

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

}  // namespace

double flight_allowance(const model::ScenarioParams& p) {
  return p.energy_budget - p.slots * p.slot_duration() * p.p_max;
}

// Cyclic projections onto the odd steps and the even steps of every path
// (each a product of independent pairs, projected in closed form), the
// altitude box, and the separations.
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

bool meets_flight_constraints(const model::ScenarioParams& p, const model::Trajectory& t) {
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  if (v.speed > 0 || v.altitude > 0 || v.separation > 0 || v.endpoints > 0 || v.heading > 0)
    return false;
  for (const model::Path& path : t.uav)
    if (model::path_flight_energy(path, p.slot_duration(), p.energy) > flight_allowance(p))
      return false;
  return true;
}

}  // namespace isac::trajectory
