// The UAV trajectory environment (docs/model.md §6.6): projection feasibility and
// optimality, start and end points, and the reward against the engine's slot
// metrics recomputed here with the penalties as stated.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/model/energy.hpp"
#include "engine/model/fixed_beams.hpp"
#include "engine/model/geometry.hpp"
#include "engine/trajectory/learned/uav_env.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "rl/ddpg/ddpg_trainer.hpp"
#include "tests/engine/trajectory/learned/uav_instance.hpp"

using isac::model::Vec3;
using isac::test::Instance;
using isac::test::make_instance;
using isac::trajectory::UavEnvironment;

namespace {

// The action map of docs/model.md §6.6, written out independently of the environment.
Vec3 desired_waypoint(const Vec3& from, const float* a, const isac::model::ScenarioParams& p) {
  auto unit = [](double x) { return (std::clamp(x, -1.0, 1.0) + 1) / 2; };
  const double speed = p.speed_min + unit(a[0]) * (p.speed_max - p.speed_min);
  const double heading = (2 * unit(a[1]) - 1) * p.heading_max;  // o_0 -> o_f is the +x axis
  const double tau = p.slot_duration();
  return {from.x + speed * tau * std::cos(heading), from.y + speed * tau * std::sin(heading),
          p.altitude_min + unit(a[2]) * (p.altitude_max - p.altitude_min)};
}

// The angle between the horizontal steps a -> b and b -> c, written out
// independently of trajectory_violations; 0 if either is a hover.
double turn_angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double x1 = b.x - a.x, y1 = b.y - a.y, x2 = c.x - b.x, y2 = c.y - b.y;
  if (std::hypot(x1, y1) <= isac::model::kMovingStep ||
      std::hypot(x2, y2) <= isac::model::kMovingStep)
    return 0.0;
  return std::abs(std::atan2(x1 * y2 - y1 * x2, x1 * x2 + y1 * y2));
}

void check_episodes(const Instance& in, int episodes, std::uint64_t seed, bool check_reward) {
  isac::trajectory::UavEnvSettings settings;
  settings.penalty = 7.0;
  settings.correction_penalty = 0.5;
  UavEnvironment env(in.p, in.nodes, in.fading, in.beams, settings);
  isac::rl::Rng rng(seed);
  Eigen::VectorXf obs(env.observation_size()), action(env.action_size());
  const auto& p = in.p;
  const double tau = p.slot_duration(), step_max = p.speed_max_3d * tau;
  double worst_speed = 0, worst_alt = 0;
  int endpoint_misses = 0, reward_mismatches = 0;
  int speed_seen = 0, separation_seen = 0, separated_episodes = 0;
  int slack_slots = 0, unseparated_with_slack = 0;
  double correction_seen = 0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(rng, obs);
    std::vector<double> energy(p.uavs, 0.0);
    // Mostly uniform actions, with runs of extreme ones that push the
    // projection hardest (flying away from o_f at full speed).
    const bool extreme = e % 3 == 0;
    for (int n = 1; n <= p.slots; ++n) {
      for (Eigen::Index i = 0; i < action.size(); ++i)
        action[i] = extreme ? (rng.uniform() < 0.5 ? -1.3f : 1.3f) : float(rng.uniform(-1, 1));
      const std::vector<Vec3> before = env.trajectory().at(n - 1);
      const auto result = env.step(action, obs);
      CHECK(result.terminal == (n == p.slots));
      CHECK(obs.allFinite());
      speed_seen += env.last_step().speed_violations;
      separation_seen += env.last_step().separation_violations;
      correction_seen += env.last_step().correction;
      if (!check_reward) continue;
      const std::vector<Vec3> now = env.trajectory().at(n);
      const auto ch = isac::model::slot_channels(now, in.nodes, in.fading[n - 1],
                                                 isac::model::link_constants(p));
      const auto m =
          isac::model::evaluate_slot(ch, in.beams[n - 1], in.nodes, p.uavs, p.noise_power, tau);
      double expected = 0;
      for (double r : m.rate) expected += r;
      int violations = 0;
      // The environment's CRB check has the scorer's relative tolerance.
      for (double c : m.crb) violations += c > p.crb_threshold * (1 + 1e-9);
      double correction = 0;
      for (int u = 0; u < p.uavs; ++u) {
        const Vec3 want = desired_waypoint(before[u], action.data() + 3 * u, p);
        violations += isac::model::distance(want, before[u]) > step_max;
        correction += isac::model::distance(want, now[u]) / step_max;
        energy[u] +=
            isac::model::slot_flight_energy(before[u], now[u], tau, p.energy) + tau * m.power[u];
        violations += energy[u] > p.energy_budget;
        for (int w = u + 1; w < p.uavs && n < p.slots; ++w)
          violations += isac::model::distance(now[u], now[w]) < p.separation_min;
      }
      expected -= settings.penalty * violations + settings.correction_penalty * correction;
      if (std::abs(result.reward - expected) > 1e-9 * std::max(1.0, std::abs(expected)))
        ++reward_mismatches;
    }
    const auto& t = env.trajectory();
    const auto v = isac::model::trajectory_violations(t, p);
    separated_episodes += v.separation <= 0.0;
    // (8h) where possible: in every slot where no UAV is pressed against the
    // reachability limit (so each has a set of some size to move in), the
    // UAVs must be at least d_min apart.
    // Each UAV's own reach ball is shrunk by its margin (docs/model.md §6.6).
    const std::vector<double> margin = isac::trajectory::reach_margins(p);
    for (int n = 1; n < p.slots; ++n) {
      bool slack = true;
      for (int u = 0; u < p.uavs; ++u)
        slack = slack && isac::model::distance(t.uav[u][n - 1], p.end) <=
                             (p.slots - n + 1) * step_max - margin[u] - 10;
      if (!slack) continue;
      ++slack_slots;
      for (int a = 0; a < p.uavs; ++a)
        for (int b = a + 1; b < p.uavs; ++b)
          unseparated_with_slack +=
              isac::model::distance(t.uav[a][n], t.uav[b][n]) < p.separation_min;
    }
    worst_speed = std::max(worst_speed, v.speed);
    worst_alt = std::max(worst_alt, v.altitude);
    for (const auto& path : t.uav) {
      endpoint_misses += !(path.front().x == p.start.x && path.front().y == p.start.y &&
                           path.front().z == p.start.z);
      endpoint_misses +=
          !(path.back().x == p.end.x && path.back().y == p.end.y && path.back().z == p.end.z);
      CHECK(static_cast<int>(path.size()) == p.slots + 1);
    }
  }
  CHECK(worst_speed <= 0.0);
  CHECK(worst_alt <= 0.0);
  CHECK(endpoint_misses == 0);
  CHECK(reward_mismatches == 0);
  // The penalty terms were exercised, so the reward check covers them.
  CHECK(speed_seen > 0);
  CHECK(correction_seen > 0);
  // All UAVs start together at o_0, yet they are separated wherever there is
  // room, and the reach margins keep UAVs that race back to o_f apart.
  CHECK(slack_slots >= episodes);  // at least slot 1, where all start together
  CHECK(unseparated_with_slack == 0);
  INFO("episodes fully separated: " << separated_episodes << " of " << episodes
                                    << ", separation penalties " << separation_seen);
  // Not a guarantee: UAVs pressed against the limit on different rays may
  // still meet, rarely.
  CHECK(separation_seen <= episodes / 100);
}

}  // namespace

TEST_CASE("random action sequences give feasible trajectories from o_0 to exactly o_f") {
  const Instance in = make_instance(50, 1);
  check_episodes(in, 300, 2, false);
}

TEST_CASE("the UAV reward is the engine's slot sum rate minus the stated penalties") {
  const Instance in = make_instance(30, 3);
  check_episodes(in, 30, 4, true);
}

namespace {

// project_waypoint against sampled points of its set: feasible, unchanged
// when already feasible, and no sampled feasible point nearer. Each trial
// draws a reach margin in [0, max_margin] (docs/model.md §6.6).
void check_projection_is_nearest(double max_margin, std::uint64_t seed) {
  isac::model::ScenarioParams p;
  isac::rl::Rng r(seed);
  const double step = p.speed_max_3d * p.slot_duration();
  for (int trial = 0; trial < 200; ++trial) {
    const int left = 1 + static_cast<int>(r.below(30));
    const double margin = max_margin > 0 ? r.uniform(0, max_margin) : 0.0;
    const double radius = left >= 2 ? left * step - margin : left * step;
    // A start inside the set of the slot before, margin included.
    Vec3 from;
    do {
      from = {p.end.x - r.uniform(0, (left + 1) * step), p.end.y + r.uniform(-200, 200),
              r.uniform(p.altitude_min, p.altitude_max)};
    } while (isac::model::distance(from, p.end) > ((left + 1) * step - margin) * 0.999);
    const Vec3 desired{from.x + r.uniform(-40, 40), from.y + r.uniform(-40, 40),
                       r.uniform(100, 250)};
    const Vec3 got = isac::trajectory::project_waypoint(from, desired, left, p, nullptr, margin);
    auto feasible = [&](const Vec3& x) {
      return x.z >= p.altitude_min && x.z <= p.altitude_max &&
             isac::model::distance(x, from) <= step && isac::model::distance(x, p.end) <= radius;
    };
    REQUIRE(feasible(got));
    if (feasible(desired)) CHECK(isac::model::distance(got, desired) == 0.0);
    const double d_got = isac::model::distance(got, desired);
    for (int s = 0; s < 300; ++s) {
      const Vec3 y{from.x + r.uniform(-step, step), from.y + r.uniform(-step, step),
                   from.z + r.uniform(-step, step)};
      if (feasible(y)) CHECK(isac::model::distance(y, desired) >= d_got - 1e-6);
    }
  }
}

}  // namespace

TEST_CASE("the projection leaves feasible waypoints alone and is the nearest feasible point") {
  check_projection_is_nearest(0.0, 8);
  // The last slot lands exactly on o_f.
  const isac::model::ScenarioParams p;
  const Vec3 last = isac::trajectory::project_waypoint({490, 251, 151}, {0, 0, 0}, 0, p);
  CHECK((last.x == p.end.x && last.y == p.end.y && last.z == p.end.z));
}

TEST_CASE("with a reach margin the projection is the nearest point of the shrunk set") {
  check_projection_is_nearest(20.0, 18);
}

TEST_CASE("reach margins: 1.2 d_min apart where they fit, capped by a step and the slack") {
  isac::model::ScenarioParams p;  // 3 UAVs, d_min 5 m, a_max tau 20 m, slack 500 m
  auto m = isac::trajectory::reach_margins(p);
  REQUIRE(m.size() == 3u);
  CHECK(m[0] == 0.0);
  CHECK(m[1] == Approx(6.0));
  CHECK(m[2] == Approx(12.0));
  p.uavs = 1;
  CHECK(isac::trajectory::reach_margins(p) == std::vector<double>{0.0});
  p.uavs = 6;  // 5 * 6 m would exceed one step of 20 m
  m = isac::trajectory::reach_margins(p);
  CHECK(m.back() == Approx(20.0));
  CHECK(m[1] == Approx(4.0));
  p.uavs = 3;
  p.end.x = p.start.x + 995;  // 5 m of slack over 50 slots of 20 m
  m = isac::trajectory::reach_margins(p);
  CHECK(m.back() <= 5.0);
  CHECK(m.back() == Approx(5.0).margin(1e-6));
}

TEST_CASE("UAVs that stay away and race back to o_f keep d_min apart") {
  // Every UAV flies the same action: full speed at the widest heading, away
  // from o_f's side, so the projection pulls all of them back along nearly
  // the same path at full speed in the last slots.
  const Instance in = make_instance(50, 6);
  isac::trajectory::UavEnvSettings settings;
  UavEnvironment env(in.p, in.nodes, in.fading, in.beams, settings);
  isac::rl::Rng rng(0);
  Eigen::VectorXf obs(env.observation_size()), action(env.action_size());
  env.reset(rng, obs);
  int separation = 0, pressed = 0;
  const double step = in.p.speed_max_3d * in.p.slot_duration();
  for (int n = 1; n <= in.p.slots; ++n) {
    for (int u = 0; u < in.p.uavs; ++u) action.segment(3 * u, 3) << 1.0f, 1.0f, -1.0f;
    env.step(action, obs);
    separation += env.last_step().separation_violations;
    const auto& t = env.trajectory();
    // UAV 0, whose margin is 0, rides its reach boundary on the way back.
    pressed += n < in.p.slots &&
               isac::model::distance(t.uav[0][n], in.p.end) > (in.p.slots - n) * step - 1e-6;
  }
  CHECK(pressed >= 5);
  CHECK(separation == 0);
  CHECK(isac::model::trajectory_violations(env.trajectory(), in.p).separation <= 0.0);
}

TEST_CASE("the projection keeps the heading change within heading_change_max") {
  isac::model::ScenarioParams p;
  p.heading_change_max = 0.3;
  isac::rl::Rng r(11);
  const double step = p.speed_max_3d * p.slot_duration();
  int turned = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int left = 10 + static_cast<int>(r.below(20));
    const Vec3 from{p.end.x - r.uniform(100, 0.8 * left * step), p.end.y + r.uniform(-60, 60),
                    r.uniform(p.altitude_min, p.altitude_max)};
    // A previous step heading roughly towards o_f.
    const double a = std::atan2(p.end.y - from.y, p.end.x - from.x) + r.uniform(-0.2, 0.2);
    const Vec3 previous{from.x - 12 * std::cos(a), from.y - 12 * std::sin(a), from.z};
    const Vec3 desired{from.x + r.uniform(-25, 25), from.y + r.uniform(-25, 25),
                       r.uniform(100, 250)};
    const Vec3 got = isac::trajectory::project_waypoint(from, desired, left, p, &previous);
    auto feasible = [&](const Vec3& x) {
      return x.z >= p.altitude_min && x.z <= p.altitude_max &&
             isac::model::distance(x, from) <= step &&
             isac::model::distance(x, p.end) <= left * step &&
             turn_angle(previous, from, x) <= p.heading_change_max;
    };
    REQUIRE(feasible(got));
    turned += turn_angle(previous, from, desired) > p.heading_change_max;
    // The set is convex (a wedge of half-angle 0.3 rad cut by a slab and
    // two balls): no sampled feasible point is nearer to the desired one.
    const double d_got = isac::model::distance(got, desired);
    for (int s = 0; s < 300; ++s) {
      const Vec3 y{from.x + r.uniform(-step, step), from.y + r.uniform(-step, step),
                   from.z + r.uniform(-step, step)};
      if (feasible(y)) CHECK(isac::model::distance(y, desired) >= d_got - 1e-6);
    }
  }
  CHECK(turned > 100);  // most desired points needed the bound
}

TEST_CASE("flights projected with a tight heading bound meet it") {
  Instance in = make_instance(50, 1);
  // The largest heading change of a flight over slots 2..N-1, and every
  // constraint trajectory_violations checks. The turn into o_f (slot N) is
  // left out: in slot N-1 the UAVs are d_min apart (8h) and then all land on
  // the one o_f, which the projection cannot both reach and turn into within
  // 0.25 rad from every side.
  const auto worst_turn = [&](double bound) {
    in.p.heading_change_max = bound;
    UavEnvironment env(in.p, in.nodes, in.fading, in.beams);
    isac::rl::Rng rng(3);
    Eigen::VectorXf obs(env.observation_size()), action(env.action_size());
    double worst = 0;
    for (int e = 0; e < 20; ++e) {
      env.reset(rng, obs);
      // Flights on schedule towards o_f (a step of the distance left over
      // the slots left) whose headings swing by up to +-0.3 rad about the
      // direction to o_f from slot to slot, straight for the last 10 slots
      // (the projection does not look ahead: a swing into the last slots
      // would leave o_f behind the allowed turn).
      for (int n = 1; n <= in.p.slots; ++n) {
        for (int u = 0; u < in.p.uavs; ++u) {
          const Vec3 from = env.trajectory().uav[u].back();
          const double left = in.p.slots - n + 1;
          const double length = std::hypot(in.p.end.x - from.x, in.p.end.y - from.y) / left;
          const double a = std::atan2(in.p.end.y - from.y, in.p.end.x - from.x) +
                           (n <= in.p.slots - 10 ? rng.uniform(-0.3, 0.3) : 0.0);
          const Vec3 to{from.x + length * std::cos(a), from.y + length * std::sin(a),
                        in.p.altitude_min + 2.0 * u};
          isac::trajectory::waypoint_to_action(from, to, in.p, 1.0f, action.data() + 3 * u);
        }
        env.step(action, obs);
      }
      const isac::model::Trajectory& t = env.trajectory();
      const auto v = isac::model::trajectory_violations(t, in.p);
      CHECK(v.speed <= 0.0);
      CHECK(v.altitude <= 0.0);
      CHECK(v.endpoints == 0.0);
      for (const auto& path : t.uav)
        for (int n = 2; n < in.p.slots; ++n)
          worst = std::max(worst, turn_angle(path[n - 2], path[n - 1], path[n]));
    }
    return worst;
  };
  CHECK(worst_turn(std::numbers::pi) > 0.4);  // unbounded, the swings turn by more than 0.25 rad
  CHECK(worst_turn(0.25) <= 0.25);
}

TEST_CASE("UAV environment input errors are reported") {
  Instance in = make_instance(10, 5);
  in.beams.pop_back();
  CHECK_THROWS_AS(UavEnvironment(in.p, in.nodes, in.fading, in.beams), std::invalid_argument);
  Instance far = make_instance(10, 5);
  far.p.slots = 10;
  far.p.horizon = 10;
  far.p.speed_max_3d = 45.0;  // still 450 m < 500 m
  CHECK_THROWS_AS(UavEnvironment(far.p, far.nodes, far.fading, far.beams), std::invalid_argument);
}

TEST_CASE("DDPG with the paper's defaults trains on the UAV environment") {
  const Instance in = make_instance(50, 9);
  UavEnvironment env(in.p, in.nodes, in.fading, in.beams),
      eval_env(in.p, in.nodes, in.fading, in.beams);
  isac::rl::DdpgConfig c;  // buffer 1600, batch 32 (paper)
  c.actor_hidden = {32, 32};
  c.critic_hidden = {32, 32};
  isac::rl::TrainSettings s;
  s.steps = 400;
  s.warmup_steps = 100;
  s.eval_every = 0;
  s.eval_episodes = 1;
  const auto curve = isac::rl::train_ddpg(env, eval_env, c, s);
  CHECK(curve.updates == 300);
  CHECK(curve.episode_return.size() == 8);
  for (double r : curve.episode_return) CHECK(std::isfinite(r));
  CHECK(std::isfinite(curve.final_eval.mean_return));
  // The greedy episode just flown is a feasible trajectory.
  const auto v = isac::model::trajectory_violations(eval_env.trajectory(), in.p);
  CHECK(v.speed <= 0.0);
  CHECK(v.altitude <= 0.0);
  CHECK(v.endpoints == 0.0);
}
