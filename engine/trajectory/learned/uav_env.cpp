#include "engine/trajectory/learned/uav_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/model/energy.hpp"
#include "engine/model/fixed_beams.hpp"
#include "engine/model/geometry.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"

namespace isac::trajectory {
namespace {

// Beams sized to meet a CRB exactly (the fixed beams' least power) land on
// the threshold up to rounding; the scorer's relative tolerance applies.
constexpr double kCrbTolerance = 1e-9;

float centred(double value, double lo, double hi) {
  return static_cast<float>(2.0 * (value - lo) / (hi - lo) - 1.0);
}

}  // namespace

UavEnvironment::UavEnvironment(const model::ScenarioParams& p, model::GroundNodes nodes,
                               std::vector<model::SlotFading> fading,
                               std::vector<model::SlotBeams> beams, const UavEnvSettings& settings)
    : p_(p),
      nodes_(std::move(nodes)),
      fading_(std::move(fading)),
      settings_(settings),
      link_(model::link_constants(p)),
      reach_margin_(reach_margins(p)) {
  if (p_.uavs <= 0 || p_.slots <= 0)
    throw std::invalid_argument("uav env: uavs and slots must be positive");
  if (static_cast<int>(fading_.size()) != p_.slots)
    throw std::invalid_argument("uav env: fading has " + std::to_string(fading_.size()) +
                                " slots, expected slots = " + std::to_string(p_.slots));
  if (nodes_.users.size() != nodes_.user_uav.size() ||
      nodes_.targets.size() != nodes_.target_uav.size())
    throw std::invalid_argument("uav env: ground nodes and their owners differ in size");
  if (!endpoints_reachable(p_))
    throw std::invalid_argument(
        "uav env: end is not reachable from start within slots at speed_max_3d");
  if (p_.altitude_min > p_.altitude_max || p_.start.z < p_.altitude_min ||
      p_.start.z > p_.altitude_max || p_.end.z < p_.altitude_min || p_.end.z > p_.altitude_max)
    throw std::invalid_argument(
        "uav env: start and end must lie within [altitude_min, altitude_max]");
  set_beams(std::move(beams));
  rl::Rng unused(0);
  rl::VectorX<float> obs(observation_size());
  reset(unused, obs);
}

int UavEnvironment::observation_size() const {
  const int users = static_cast<int>(nodes_.users.size());
  const int targets = static_cast<int>(nodes_.targets.size());
  return 3 * p_.uavs + 2 * (users + targets) + 1 + p_.uavs + users + targets;
}

void UavEnvironment::set_beams(std::vector<model::SlotBeams> beams) {
  if (settings_.fixed_beams_at_positions) {
    if (!beams.empty())
      throw std::invalid_argument("uav env: beams given with fixed_beams_at_positions");
    return;
  }
  if (static_cast<int>(beams.size()) != p_.slots)
    throw std::invalid_argument("uav env: beams have " + std::to_string(beams.size()) +
                                " slots, expected slots = " + std::to_string(p_.slots));
  beams_ = std::move(beams);
}

void UavEnvironment::reset(rl::Rng&, rl::VectorRef<float> observation) {
  trajectory_.uav.assign(p_.uavs, model::Path{p_.start});
  energy_used_.assign(p_.uavs, 0.0);
  slot_ = 0;
  report_ = {};
  // Before the first step the beam information is that of slot 1 at o_0.
  evaluate(trajectory_.at(0), 0);
  observe(observation);
}

void UavEnvironment::evaluate(const std::vector<model::Vec3>& positions, int slot_index) {
  const model::SlotChannels ch =
      model::slot_channels(positions, nodes_, fading_[slot_index], link_);
  const bool at_positions = settings_.fixed_beams_at_positions;
  if (at_positions)
    slot_beams_ =
        model::fixed_beams(ch, nodes_, p_.uavs, {p_.p_max, p_.noise_power, p_.crb_threshold});
  const model::SlotBeams& beams = at_positions ? slot_beams_ : beams_[slot_index];
  metrics_ = model::evaluate_slot(ch, beams, nodes_, p_.uavs, p_.noise_power, p_.slot_duration());
}

rl::StepResult UavEnvironment::step(const rl::ConstVectorRef<float>& action,
                                    rl::VectorRef<float> observation) {
  if (slot_ >= p_.slots) throw std::logic_error("uav env: step after the last slot; call reset");
  if (action.size() != action_size())
    throw std::invalid_argument("uav env: action has size " + std::to_string(action.size()) +
                                ", expected " + std::to_string(action_size()));
  const double tau = p_.slot_duration();
  const double step_max = p_.speed_max_3d * tau;
  const int n = slot_ + 1;  // the slot being flown
  UavStepReport r;
  std::vector<model::Vec3> next(p_.uavs);
  for (int u = 0; u < p_.uavs; ++u) {
    const model::Vec3& from = trajectory_.uav[u].back();
    const model::Vec3 desired = action_to_waypoint(from, action.data() + 3 * u, p_);
    const model::Path& path = trajectory_.uav[u];
    const model::Vec3* previous = path.size() >= 2 ? &path[path.size() - 2] : nullptr;
    next[u] = project_waypoint(from, desired, p_.slots - n, p_, previous, reach_margin_[u]);
    if (n < p_.slots) next[u] = separate(from, previous, next[u], next, u);
    if (model::distance(desired, from) > step_max) ++r.speed_violations;
    r.correction += model::distance(desired, next[u]) / step_max;
  }
  evaluate(next, n - 1);
  for (double rate : metrics_.rate) r.sum_rate += rate;
  for (double c : metrics_.crb)
    if (!(c <= p_.crb_threshold * (1 + kCrbTolerance))) ++r.crb_violations;  // +inf counts
  for (int u = 0; u < p_.uavs; ++u) {
    energy_used_[u] +=
        model::slot_flight_energy(trajectory_.uav[u].back(), next[u], tau, p_.energy) +
        tau * metrics_.power[u];
    if (energy_used_[u] > p_.energy_budget) ++r.energy_violations;
  }
  if (n < p_.slots) {
    for (int a = 0; a < p_.uavs; ++a)
      for (int b = a + 1; b < p_.uavs; ++b)
        if (model::distance(next[a], next[b]) < p_.separation_min) ++r.separation_violations;
  }
  const int violations =
      r.crb_violations + r.energy_violations + r.speed_violations + r.separation_violations;
  r.score = r.sum_rate - settings_.penalty * violations;
  r.reward = r.score - settings_.correction_penalty * r.correction;
  for (int u = 0; u < p_.uavs; ++u) trajectory_.uav[u].push_back(next[u]);
  slot_ = n;
  report_ = r;
  observe(observation);
  rl::StepResult out;
  out.reward = r.reward;
  out.terminal = slot_ == p_.slots;  // the horizon is part of the task
  return out;
}

model::Vec3 UavEnvironment::separate(const model::Vec3& from, const model::Vec3* previous,
                                     const model::Vec3& waypoint,
                                     const std::vector<model::Vec3>& placed, int count) const {
  const auto clear = [&](const model::Vec3& x) {
    for (int w = 0; w < count; ++w)
      if (model::distance(x, placed[w]) < p_.separation_min) return false;
    return true;
  };
  if (clear(waypoint)) return waypoint;
  // Shift by 1.5, 3 or 6 d_min in 14 directions and project again, so the
  // candidates keep (8e)-(8g); the nearest clear one of the smallest size
  // that has one wins, else the waypoint stays and the separation penalty
  // applies.
  const model::Vec3 directions[] = {{0, 0, 1},  {0, 0, -1}, {0, 1, 0},  {0, -1, 0}, {1, 0, 0},
                                    {-1, 0, 0}, {0, 1, 1},  {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                    {1, 1, 0},  {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}};
  const int left = p_.slots - (slot_ + 1);
  model::Vec3 best = waypoint;
  double best_move = std::numeric_limits<double>::infinity();
  for (double size : {1.5, 3.0, 6.0}) {
    for (const auto& d : directions) {
      const double s = size * p_.separation_min / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      const model::Vec3 c =
          project_waypoint(from, {waypoint.x + s * d.x, waypoint.y + s * d.y, waypoint.z + s * d.z},
                           left, p_, previous, reach_margin_[count]);
      const double move = model::distance(c, waypoint);
      if (move < best_move && clear(c)) {
        best = c;
        best_move = move;
      }
    }
    if (best_move < std::numeric_limits<double>::infinity()) break;
  }
  return best;
}

void UavEnvironment::observe(rl::VectorRef<float> obs) const {
  Eigen::Index i = 0;
  const double area = p_.area_size;
  for (int u = 0; u < p_.uavs; ++u) {
    const model::Vec3& o = trajectory_.uav[u].back();
    obs[i++] = centred(o.x, 0, area);
    obs[i++] = centred(o.y, 0, area);
    obs[i++] = centred(o.z, p_.altitude_min, p_.altitude_max);
  }
  for (const auto& pt : nodes_.users) {
    obs[i++] = centred(pt.x, 0, area);
    obs[i++] = centred(pt.y, 0, area);
  }
  for (const auto& pt : nodes_.targets) {
    obs[i++] = centred(pt.x, 0, area);
    obs[i++] = centred(pt.y, 0, area);
  }
  obs[i++] = centred(slot_, 0, p_.slots);
  for (int u = 0; u < p_.uavs; ++u)
    obs[i++] = static_cast<float>(1.0 - energy_used_[u] / p_.energy_budget);
  const double tau = p_.slot_duration();
  // Spectral efficiency in units of 10 bit/s/Hz, clipped.
  for (double rate : metrics_.rate) obs[i++] = static_cast<float>(std::min(rate / tau / 10.0, 1.0));
  // CRB margin in decades, clipped to +-3; an unbounded CRB is the worst case.
  for (double c : metrics_.crb) {
    const double margin = std::isfinite(c) && c > 0 ? std::log10(p_.crb_threshold / c) : -3.0;
    obs[i++] = static_cast<float>(std::clamp(margin, -3.0, 3.0) / 3.0);
  }
}

}  // namespace isac::trajectory
