#include "engine/trajectory/model_based/sca_step.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/slot_gradient.hpp"
#include "engine/trajectory/beam_tracker.hpp"
#include "engine/trajectory/flight_feasibility.hpp"

namespace isac::trajectory {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// The energy is treated as active this much (J) below its allowance.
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
