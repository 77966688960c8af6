#include "engine/algorithms/solution_metrics.hpp"

#include <algorithm>
#include <limits>

#include "engine/model/energy.hpp"

namespace isac::algorithms {

std::vector<model::SlotChannels> trajectory_channels(const model::ScenarioParams& p,
                                                     const scenario::Realization& r,
                                                     const model::Trajectory& trajectory) {
  const model::LinkConstants k = model::link_constants(p);
  std::vector<model::SlotChannels> out;
  out.reserve(p.slots);
  for (int n = 0; n < p.slots; ++n)
    out.push_back(model::slot_channels(trajectory.at(n + 1), r.nodes, r.slots[n], k));
  return out;
}

JobResult score_solution(const model::ScenarioParams& p, const scenario::Realization& r,
                         const model::Trajectory& trajectory,
                         const std::vector<model::SlotChannels>& channels,
                         const std::vector<model::SlotBeams>& beams) {
  const int uavs = p.uavs;
  const int slots = p.slots;
  const double tau = p.slot_duration();
  const std::size_t targets = r.nodes.targets.size();

  JobResult out;
  out.slot_rates.assign(slots, 0.0);
  out.slot_crbs.assign(static_cast<std::size_t>(slots) * targets, 0.0);
  out.energy_per_uav.assign(uavs, 0.0);
  double worst_margin = std::numeric_limits<double>::infinity();
  std::size_t met = 0;

  for (int n = 0; n < slots; ++n) {
    const model::SlotChannels& ch = channels[n];
    const model::SlotMetrics m =
        model::evaluate_slot(ch, beams[n], r.nodes, uavs, p.noise_power, tau);
    for (double rate : m.rate) out.slot_rates[n] += rate;
    for (std::size_t t = 0; t < targets; ++t) {
      const double crb = m.crb[t];
      out.slot_crbs[n * targets + t] = std::min(crb, std::numeric_limits<double>::max());
      const double margin = (p.crb_threshold - crb) / p.crb_threshold;
      worst_margin = std::min(worst_margin, margin);
      if (margin >= -kRelativeTolerance) ++met;
    }
    for (int u = 0; u < uavs; ++u) {
      out.violations.power = std::max(out.violations.power, (m.power[u] - p.p_max) / p.p_max);
      out.energy_per_uav[u] += tau * m.power[u];
    }
  }
  for (int u = 0; u < uavs; ++u) {
    out.energy_per_uav[u] += model::path_flight_energy(trajectory.uav[u], tau, p.energy);
    out.violations.energy = std::max(out.violations.energy,
                                     (out.energy_per_uav[u] - p.energy_budget) / p.energy_budget);
  }
  const model::TrajectoryViolations tv = model::trajectory_violations(trajectory, p);
  out.violations.speed = tv.speed;
  out.violations.altitude = tv.altitude;
  out.violations.separation = tv.separation;
  out.violations.endpoints = tv.endpoints;

  for (double rate : out.slot_rates) out.sum_rate += rate;
  out.mean_spectral_efficiency = out.sum_rate / (slots * tau);
  const std::size_t pairs = static_cast<std::size_t>(slots) * targets;
  out.crb_satisfaction = pairs ? static_cast<double>(met) / pairs : 1.0;
  out.worst_crb_margin = pairs ? std::max(worst_margin, -std::numeric_limits<double>::max()) : 0.0;
  for (const model::Point2& l : r.nodes.users) out.users.insert(out.users.end(), {l.x, l.y});
  for (const model::Point2& l : r.nodes.targets) out.targets.insert(out.targets.end(), {l.x, l.y});
  out.trajectory.reserve(static_cast<std::size_t>(uavs) * (slots + 1) * 3);
  for (const model::Path& path : trajectory.uav)
    for (const model::Vec3& o : path) out.trajectory.insert(out.trajectory.end(), {o.x, o.y, o.z});
  // A learner's own best flight replaces these where there is one.
  out.learned_trajectory = out.trajectory;
  out.learned_sum_rate = out.sum_rate;

  ConstraintViolations& v = out.violations;
  v.power = std::max(0.0, v.power);
  v.energy = std::max(0.0, v.energy);
  const bool violated = v.power > kRelativeTolerance || v.energy > kRelativeTolerance ||
                        v.speed > kLengthTolerance || v.altitude > kLengthTolerance ||
                        v.separation > kLengthTolerance || v.endpoints > kLengthTolerance ||
                        tv.heading > kRelativeTolerance;
  if (violated)
    out.status = JobStatus::violated;
  else if (met < pairs)
    out.status = JobStatus::crb_unmet;
  return out;
}

}  // namespace isac::algorithms
