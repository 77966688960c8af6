// The trajectory step (docs/model.md §6.6): DDPG and A2C learners on the UAV
// environment give feasible trajectories, DDPG agents batched across jobs
// train bit-identically to agents trained alone, and the TWOBF environment
// rewards the fixed beams recomputed at the positions flown.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "engine/model/fixed_beams.hpp"
#include "engine/model/trajectory.hpp"
#include "engine/trajectory/learned/greedy_record.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "rl/evaluate.hpp"
#include "tests/engine/trajectory/learned/uav_instance.hpp"

using namespace isac;
using isac::test::Instance;
using isac::test::make_instance;
using isac::trajectory::UavEnvironment;

namespace {

trajectory::LearnerSettings small_settings() {
  trajectory::LearnerSettings s;
  s.episodes = 4;
  s.hidden = 16;
  s.batch_size = 8;
  s.evaluations = 2;
  return s;
}

bool same_bits(const model::Trajectory& a, const model::Trajectory& b) {
  if (a.uav.size() != b.uav.size()) return false;
  for (std::size_t u = 0; u < a.uav.size(); ++u)
    if (a.uav[u].size() != b.uav[u].size() ||
        std::memcmp(a.uav[u].data(), b.uav[u].data(), a.uav[u].size() * sizeof(model::Vec3)))
      return false;
  return true;
}

void check_feasible(const model::Trajectory& t, const model::ScenarioParams& p) {
  REQUIRE(t.uavs() == p.uavs);
  REQUIRE(t.slots() == p.slots);
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  CHECK(v.speed <= 1e-6);
  CHECK(v.altitude <= 1e-6);
  CHECK(v.endpoints <= 1e-6);
  CHECK(v.separation <= 1e-6);
}

}  // namespace

TEST_CASE("a DDPG agent batched with other jobs' agents learns the trajectory it learns alone") {
  const Instance a = make_instance(10, 1, 100), b = make_instance(10, 2, 100);
  UavEnvironment env_a(a.p, a.nodes, a.fading, a.beams), env_b(b.p, b.nodes, b.fading, b.beams);
  const auto s = small_settings();
  const model::Trajectory line = trajectory::straight_line(a.p);
  const trajectory::TrajectoryTask alone[] = {{&env_a, 77, &line}};
  trajectory::LearnerTiming timing;
  const auto solo = trajectory::learn_trajectories_ddpg(alone, s, 1, &timing);
  // Agent of job a second in a batch of two, on two threads, next to an
  // agent without demonstration.
  const trajectory::TrajectoryTask batch[] = {{&env_b, 5, nullptr}, {&env_a, 77, &line}};
  const auto both = trajectory::learn_trajectories_ddpg(batch, s, 2);
  REQUIRE(both.size() == 2);
  CHECK(same_bits(solo[0].trajectory, both[1].trajectory));
  CHECK(std::memcmp(&solo[0].flight_score, &both[1].flight_score, sizeof(double)) == 0);
  CHECK(timing.update_s > 0);
  CHECK(timing.env_s > 0);
  check_feasible(solo[0].trajectory, a.p);
  check_feasible(both[0].trajectory, b.p);
  // Another seed is another agent (without a demonstration, which may win
  // the step for any seed).
  const trajectory::TrajectoryTask seed77[] = {{&env_a, 77, nullptr}};
  const trajectory::TrajectoryTask seed78[] = {{&env_a, 78, nullptr}};
  CHECK_FALSE(same_bits(trajectory::learn_trajectories_ddpg(seed77, s)[0].trajectory,
                        trajectory::learn_trajectories_ddpg(seed78, s)[0].trajectory));
}

TEST_CASE("the DDPG step keeps the best of its independent agents' flights") {
  const Instance a = make_instance(10, 1, 100);
  const UavEnvironment env(a.p, a.nodes, a.fading, a.beams);
  auto s = small_settings();
  s.agents = 3;
  const model::Trajectory line = trajectory::straight_line(a.p);
  const auto best = trajectory::learn_trajectory_ddpg(env, 41, &line, s);
  check_feasible(best.trajectory, a.p);
  // The same agents, trained as a batch of tasks: agent 0 carries the step's
  // seed, and the step returns the most feasible, then highest-return one.
  std::vector<UavEnvironment> envs(3, env);
  std::vector<trajectory::TrajectoryTask> tasks;
  for (int b = 0; b < 3; ++b)
    tasks.push_back({&envs[b], b == 0 ? 41 : rl::Rng(41, b).next_u64(), &line});
  const auto all = trajectory::learn_trajectories_ddpg(tasks, s);
  REQUIRE(all.size() == 3);
  int found = 0;
  for (const auto& l : all) {
    CHECK((l.violations > best.violations ||
           (l.violations == best.violations && l.flight_score <= best.flight_score)));
    found += same_bits(l.trajectory, best.trajectory);
  }
  CHECK(found >= 1);
  // One agent is the single task of its seed.
  s.agents = 1;
  const trajectory::TrajectoryTask one[] = {{&envs[0], 41, &line}};
  CHECK(same_bits(trajectory::learn_trajectory_ddpg(env, 41, &line, s).trajectory,
                  trajectory::learn_trajectories_ddpg(one, s)[0].trajectory));
  s.agents = 0;
  CHECK_THROWS_AS(trajectory::learn_trajectory_ddpg(env, 41, &line, s), std::invalid_argument);
}

TEST_CASE("the greedy record keeps the most feasible, then highest-scoring episode") {
  const Instance a = make_instance(10, 3, 100);
  UavEnvironment env(a.p, a.nodes, a.fading, a.beams), replay(env);
  trajectory::GreedyRecord record(env);
  CHECK_FALSE(record.has_best());
  rl::Rng rng(0);
  rl::VectorX<float> obs(env.observation_size()), act(env.action_size());
  double best = 0;
  int best_violations = 1 << 30;
  model::Trajectory best_path;
  for (float level : {0.0f, 0.9f, -0.9f, 0.3f, -1.0f}) {
    const rl::Policy constant = [&](const rl::ConstVectorRef<float>&, rl::VectorRef<float> x) {
      x.setConstant(level);
    };
    rl::evaluate_policy(record, constant, 1, rng);
    // The same episode by hand.
    replay.reset(rng, obs);
    act.setConstant(level);
    double ret = 0;
    int violations = 0;
    for (int n = 0; n < a.p.slots; ++n) {
      replay.step(act, obs);
      const auto& r = replay.last_step();
      // The score: the slot's rate minus the violation penalties (default
      // xi = 10), without the correction term of the reward.
      ret += r.sum_rate - 10.0 * (r.crb_violations + r.energy_violations + r.speed_violations +
                                  r.separation_violations);
      violations += r.energy_violations + r.separation_violations > 0;
    }
    if (violations < best_violations || (violations == best_violations && ret > best)) {
      best = ret;
      best_violations = violations;
      best_path = replay.trajectory();
    }
  }
  REQUIRE(record.episodes() == 5);
  CHECK(record.best_score() == best);
  CHECK(record.best_violations() == best_violations);
  CHECK(same_bits(record.best_trajectory(), best_path));
}

TEST_CASE("A2C trajectory step: feasible, and a function of its seed") {
  const Instance a = make_instance(10, 4, 100);
  const UavEnvironment env(a.p, a.nodes, a.fading, a.beams);
  const auto s = small_settings();
  const auto one = trajectory::learn_trajectory_a2c(env, 3, s);
  const auto again = trajectory::learn_trajectory_a2c(env, 3, s);
  const auto other = trajectory::learn_trajectory_a2c(env, 4, s);
  check_feasible(one.trajectory, a.p);
  CHECK(same_bits(one.trajectory, again.trajectory));
  CHECK_FALSE(same_bits(one.trajectory, other.trajectory));
}

TEST_CASE("with fixed beams at the positions flown, the reward uses the fixed beams there") {
  const Instance a = make_instance(10, 6, 100);
  trajectory::UavEnvSettings settings;
  settings.fixed_beams_at_positions = true;
  settings.penalty = 0;
  settings.correction_penalty = 0;
  CHECK_THROWS_AS(UavEnvironment(a.p, a.nodes, a.fading, a.beams, settings), std::invalid_argument);
  UavEnvironment env(a.p, a.nodes, a.fading, {}, settings);
  rl::Rng rng(1);
  rl::VectorX<float> obs(env.observation_size()), action(env.action_size());
  env.reset(rng, obs);
  const model::LinkConstants k = model::link_constants(a.p);
  for (int n = 0; n < a.p.slots; ++n) {
    for (int i = 0; i < action.size(); ++i) action[i] = float(rng.uniform(-1, 1));
    const double reward = env.step(action, obs).reward;
    const auto ch = model::slot_channels(env.trajectory().at(n + 1), a.nodes, a.fading[n], k);
    const auto beams =
        model::fixed_beams(ch, a.nodes, a.p.uavs, {a.p.p_max, a.p.noise_power, a.p.crb_threshold});
    double rate = 0;
    for (double r :
         model::evaluate_slot(ch, beams, a.nodes, a.p.uavs, a.p.noise_power, a.p.slot_duration())
             .rate)
      rate += r;
    CHECK(reward == Approx(rate).epsilon(1e-12));
  }
}

TEST_CASE("waypoint_to_action inverts the action map inside the box, clips outside") {
  const model::ScenarioParams p;
  rl::Rng rng(3);
  const model::Vec3 from{120, 240, 170};
  for (int i = 0; i < 200; ++i) {
    float a[3], back[3];
    for (float& x : a) x = float(rng.uniform(-0.95, 0.95));
    const model::Vec3 to = trajectory::action_to_waypoint(from, a, p);
    trajectory::waypoint_to_action(from, to, p, 0.97f, back);
    for (int k = 0; k < 3; ++k) CHECK(back[k] == Approx(a[k]).margin(1e-5));
  }
  float a[3];
  trajectory::waypoint_to_action(from, {from.x - 50, from.y, 300}, p, 0.97f, a);
  CHECK(a[0] == 0.97f);            // 50 m/s: beyond the fastest speed
  CHECK(std::abs(a[1]) == 0.97f);  // backwards: beyond the widest heading
  CHECK(a[2] == 0.97f);            // above the ceiling
}

TEST_CASE("trajectory step settings are refused when they cannot train") {
  const Instance a = make_instance(10, 1, 100);
  UavEnvironment env(a.p, a.nodes, a.fading, a.beams);
  const trajectory::TrajectoryTask task[] = {{&env, 1, nullptr}};
  auto s = small_settings();
  s.episodes = 1;  // only the warm-up episode
  CHECK_THROWS_AS(trajectory::learn_trajectories_ddpg(task, s), std::invalid_argument);
  const model::Trajectory wrong = trajectory::straight_line(make_instance(12, 1, 100).p);
  const trajectory::TrajectoryTask misfit[] = {{&env, 1, &wrong}};
  CHECK_THROWS_AS(trajectory::learn_trajectories_ddpg(misfit, small_settings()),
                  std::invalid_argument);
}
