#include "engine/params/scenario_checks.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/model/trajectory.hpp"
#include "engine/params/param_value.hpp"

namespace isac::params {

namespace {

std::string num(double x) {
  return real_text(x);
}

// Straight-line distances are compared with a relative slack so that a plan
// that is exactly tight (e.g. 500 m at 10 m/s for 50 s) is accepted.
bool exceeds(double a, double b) {
  return a > b + 1e-9 * std::max(1.0, std::abs(b));
}

}  // namespace

std::vector<Contradiction> contradictions(const model::ScenarioParams& p) {
  std::vector<Contradiction> out;
  const auto count_lengths = [&](const std::string& key, std::size_t size) {
    if (size != static_cast<std::size_t>(p.uavs))
      out.push_back({"length " + key,
                     {key, "uavs"},
                     key + " has " + std::to_string(size) + (size == 1 ? " entry" : " entries") +
                         " but uavs = " + std::to_string(p.uavs) + " (one per UAV)"});
  };
  count_lengths("users_per_uav", p.users_per_uav.size());
  count_lengths("targets_per_uav", p.targets_per_uav.size());
  count_lengths("cluster_centres", p.cluster_centres.size());

  const bool altitudes_ordered = !(p.altitude_min > p.altitude_max);
  if (!altitudes_ordered)
    out.push_back({"altitude order",
                   {"altitude_min", "altitude_max"},
                   "altitude_min = " + num(p.altitude_min) +
                       " exceeds altitude_max = " + num(p.altitude_max)});
  const bool speeds_ordered = !(p.speed_min > p.speed_max);
  if (!speeds_ordered)
    out.push_back({"speed order",
                   {"speed_min", "speed_max"},
                   "speed_min = " + num(p.speed_min) + " exceeds speed_max = " + num(p.speed_max)});
  if (altitudes_ordered) {
    for (const auto& [key, o] : {std::pair{"start", p.start}, std::pair{"end", p.end}}) {
      if (o.z < p.altitude_min || o.z > p.altitude_max)
        out.push_back({std::string(key) + " altitude",
                       {key, "altitude_min", "altitude_max"},
                       std::string(key) + " altitude " + num(o.z) +
                           " is outside [altitude_min, altitude_max] = [" + num(p.altitude_min) +
                           ", " + num(p.altitude_max) + "]"});
    }
  }

  const double dx = p.end.x - p.start.x;
  const double dy = p.end.y - p.start.y;
  const double dz = p.end.z - p.start.z;
  const double distance = std::hypot(dx, dy);
  const double distance_3d = std::sqrt(dx * dx + dy * dy + dz * dz);
  // "At start" to rounding of the coordinates themselves (not of area_size,
  // which the positions need not relate to).
  const double scale = std::max(
      {1.0, std::abs(p.start.x), std::abs(p.start.y), std::abs(p.end.x), std::abs(p.end.y)});
  if (distance <= 1e-9 * scale) {
    out.push_back({"no direction",
                   {"end", "start"},
                   "end is horizontally at start, so headings (measured from the direction "
                   "start -> end) have no reference"});
    return out;
  }
  const std::string from_to = num(distance) + " m from start";
  if (exceeds(distance, p.speed_max * p.horizon))
    out.push_back({"reach",
                   {"horizon", "speed_max", "end", "start"},
                   "end is " + from_to +
                       " horizontally, farther than speed_max * horizon = " + num(p.speed_max) +
                       " * " + num(p.horizon) + " = " + num(p.speed_max * p.horizon) + " m"});
  if (exceeds(distance_3d, p.speed_max_3d * p.horizon))
    out.push_back(
        {"reach 3d",
         {"horizon", "speed_max_3d", "end", "start"},
         "end is " + num(distance_3d) +
             " m from start, farther than speed_max_3d * horizon = " + num(p.speed_max_3d) + " * " +
             num(p.horizon) + " = " + num(p.speed_max_3d * p.horizon) + " m"});
  // Every slot moves at least speed_min * tau, of which at least cos(heading_max)
  // goes towards end; beyond the start-end distance no trajectory lands on end.
  const double least_advance = p.speed_min * p.horizon * std::cos(p.heading_max);
  if (speeds_ordered && exceeds(least_advance, distance))
    out.push_back({"overshoot",
                   {"speed_min", "horizon", "heading_max", "end", "start"},
                   "at speed_min = " + num(p.speed_min) + " m/s for horizon = " + num(p.horizon) +
                       " s with headings within heading_max = " + num(p.heading_max) +
                       " rad, every UAV advances at least " + num(least_advance) +
                       " m towards end, more than the " + num(distance) + " m from start to end"});

  // The straight-line baseline (docs/model.md §6.3) flies UAV u
  // at its cruise altitude, climbing there in the first slot and descending in
  // the last.
  const double top = model::cruise_altitude(p, p.uavs - 1);
  if (altitudes_ordered && p.uavs > 1 && exceeds(top, p.altitude_max)) {
    out.push_back({"stack",
                   {"separation_min", "uavs", "altitude_max", "altitude_min"},
                   "the straight-line baseline flies UAV u at altitude_min + u * separation_min, "
                   "up to " +
                       num(p.altitude_min) + " + " + std::to_string(p.uavs - 1) + " * " +
                       num(p.separation_min) + " = " + num(top) +
                       " m, above altitude_max = " + num(p.altitude_max)});
  } else if (altitudes_ordered) {
    const double tau = p.horizon / p.slots;
    const double step = distance / p.slots;
    double worst_climb = 0;
    for (int u = 0; u < p.uavs; ++u) {
      const double cruise = model::cruise_altitude(p, u);
      worst_climb =
          std::max({worst_climb, std::abs(cruise - p.start.z), std::abs(cruise - p.end.z)});
    }
    const double first_slot = std::hypot(step, worst_climb);
    if (exceeds(first_slot, p.speed_max_3d * tau))
      out.push_back({"climb",
                     {"speed_max_3d", "separation_min", "slots", "horizon", "altitude_min", "start",
                      "end", "uavs"},
                     "the straight-line baseline changes altitude by up to " + num(worst_climb) +
                         " m in its first or last slot, a 3D step of " + num(first_slot) +
                         " m, more than speed_max_3d * horizon / slots = " +
                         num(p.speed_max_3d * tau) + " m"});
  }

  for (std::size_t u = 0; u < p.cluster_centres.size(); ++u) {
    const model::Point2 c = p.cluster_centres[u];
    if (c.x < 0 || c.y < 0 || c.x > p.area_size || c.y > p.area_size) {
      out.push_back(
          {"centre",
           {"cluster_centres", "area_size"},
           "centre " + std::to_string(u + 1) + " [" + num(c.x) + ", " + num(c.y) +
               "] is outside the area [0, area_size]^2 with area_size = " + num(p.area_size)});
      break;
    }
  }
  if (p.batch_size > p.replay_size)
    out.push_back({"batch",
                   {"batch_size", "replay_size"},
                   "batch_size = " + std::to_string(p.batch_size) +
                       " exceeds replay_size = " + std::to_string(p.replay_size)});
  return out;
}

}  // namespace isac::params
