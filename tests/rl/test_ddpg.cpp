#include <catch2/catch.hpp>

#include "rl/ddpg/ddpg_agents.hpp"
#include "rl/ddpg/ddpg_loop.hpp"
#include "rl/ddpg/ddpg_trainer.hpp"
#include "rl/envs/pendulum.hpp"
#include "rl/evaluate.hpp"

using isac::rl::DdpgAgents;
using isac::rl::DdpgConfig;
using isac::rl::Rng;

namespace {

DdpgConfig small_config() {
  DdpgConfig c;
  c.actor_hidden = {32, 32};
  c.critic_hidden = {32, 32};
  c.batch_size = 16;
  c.replay_size = 100;
  return c;
}

// Feeds agent `agent` the deterministic stream of transitions of data id b.
void feed_as(DdpgAgents& agents, int agent, int b, int count) {
  Eigen::VectorXf o(4), n(4), a(2);
  for (int i = 0; i < count; ++i) {
    o << float(b), float(i) / count, std::sin(float(i)), 1.0f;
    n = o * 0.9f;
    a << std::cos(float(i + b)), 0.5f;
    agents.remember(agent, o, a, std::sin(0.1 * i) - 0.2 * b, n, i % 17 == 0);
  }
}

// Feeds agent b a deterministic stream of transitions that depends on b only.
void feed(DdpgAgents& agents, int b, int count) {
  feed_as(agents, b, b, count);
}

}  // namespace

TEST_CASE("agent b's DDPG result does not depend on the number of agents or threads") {
  const DdpgConfig c = small_config();
  DdpgAgents solo(4, 2, c, 1, 42);
  DdpgAgents many(4, 2, c, 5, 42);
  many.set_threads(2);
  feed(solo, 0, 60);
  for (int b = 0; b < 5; ++b) feed(many, b, 60);
  for (int k = 0; k < 20; ++k) {
    solo.update();
    many.update();
  }
  CHECK(many.updates(0) == 20);
  // Bitwise identical: the same arithmetic on the same data.
  CHECK((solo.actor_parameters(0) - many.actor_parameters(0)).cwiseAbs().maxCoeff() == 0.0f);
  CHECK((solo.critic_parameters(0) - many.critic_parameters(0)).cwiseAbs().maxCoeff() == 0.0f);
  // Different agents really are different.
  CHECK((many.actor_parameters(1) - many.actor_parameters(0)).cwiseAbs().maxCoeff() > 0.0f);

  DdpgAgents two(4, 2, c, 2, 42);
  feed(two, 0, 60);
  feed(two, 1, 60);
  for (int k = 0; k < 20; ++k) two.update();
  CHECK((two.actor_parameters(1) - many.actor_parameters(1)).cwiseAbs().maxCoeff() == 0.0f);
}

TEST_CASE("an agent seeded on its own trains the same at any position of any batch") {
  const DdpgConfig c = small_config();
  DdpgAgents alone(4, 2, c, std::vector<std::uint64_t>{1234});
  DdpgAgents batch(4, 2, c, std::vector<std::uint64_t>{7, 8, 1234});
  batch.set_threads(2);
  // The same transitions for the seeded agent in both batches.
  feed(alone, 0, 60);
  for (int b = 0; b < 2; ++b) feed(batch, b, 60);
  feed_as(batch, 2, 0, 60);
  for (int k = 0; k < 15; ++k) {
    alone.update();
    batch.update();
  }
  CHECK((alone.actor_parameters(0) - batch.actor_parameters(2)).cwiseAbs().maxCoeff() == 0.0f);
  CHECK((alone.critic_parameters(0) - batch.critic_parameters(2)).cwiseAbs().maxCoeff() == 0.0f);
  Eigen::VectorXf obs = Eigen::VectorXf::Constant(4, 0.3f), x(2), y(2);
  alone.explore(0, obs, x);
  batch.explore(2, obs, y);
  CHECK(x == y);
  // A lone agent with its own seed s is agent 0 of the (s, b) keying, so
  // single-agent training (train_ddpg) keeps its streams.
  DdpgAgents indexed(4, 2, c, 1, 1234);
  CHECK((indexed.actor_parameters(0) -
         DdpgAgents(4, 2, c, std::vector<std::uint64_t>{1234}).actor_parameters(0))
            .cwiseAbs()
            .maxCoeff() == 0.0f);
}

TEST_CASE("imitation fits the actor to the stored actions") {
  DdpgConfig c = small_config();
  c.actor_lr = 3e-3;
  DdpgAgents agents(4, 2, c, std::vector<std::uint64_t>{5});
  feed(agents, 0, 30);
  // Squared error of both action components over the stored states, and the
  // largest error of the second, constant one (easy to fit).
  const auto error = [&](double& constant_part) {
    double e = 0;
    constant_part = 0;
    Eigen::VectorXf o(4), a(2), mu(2);
    for (int i = 0; i < 30; ++i) {
      o << 0.0f, float(i) / 30, std::sin(float(i)), 1.0f;
      a << std::cos(float(i)), 0.5f;
      agents.act(0, o, mu);
      e += (mu - a).squaredNorm();
      constant_part = std::max(constant_part, double(std::abs(mu[1] - a[1])));
    }
    return e;
  };
  double constant_before = 0, constant_after = 0;
  const double before = error(constant_before);
  agents.imitate(0, 600);
  CHECK(error(constant_after) < 0.5 * before);
  CHECK(constant_before > 0.3);
  CHECK(constant_after < 0.05);
  CHECK(agents.updates(0) == 0);  // not a DDPG update
}

TEST_CASE("DDPG configuration errors name the key") {
  DdpgConfig c;
  c.tau = 0;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("tau"));
  c = DdpgConfig{};
  c.batch_size = 0;
  CHECK_THROWS_AS(DdpgAgents(3, 1, c, 1, 0), std::invalid_argument);
  CHECK(DdpgConfig{}.replay_size == 1600);
  CHECK(DdpgConfig{}.batch_size == 32);
}

TEST_CASE("DDPG makes clear progress over the random policy on Pendulum (smoke)") {
  isac::rl::Pendulum env, eval_env;
  DdpgConfig c = isac::rl::pendulum_ddpg_config();
  c.actor_hidden = {64, 64};
  c.critic_hidden = {64, 64};
  c.batch_size = 64;
  isac::rl::TrainSettings s;
  s.steps = 6000;
  s.warmup_steps = 1000;
  s.eval_every = 0;
  s.seed = 3;
  const auto curve = isac::rl::train_ddpg(env, eval_env, c, s);

  Rng policy_rng(5), eval_rng(6);
  const isac::rl::Policy random = [&](const isac::rl::ConstVectorRef<float>&,
                                      isac::rl::VectorRef<float> a) {
    a[0] = static_cast<float>(policy_rng.uniform(-1, 1));
  };
  const auto baseline = isac::rl::evaluate_policy(eval_env, random, 20, eval_rng);
  INFO("random " << baseline.mean_return << ", ddpg " << curve.final_eval.mean_return);
  CHECK(baseline.mean_return < -900);  // published: about -1200 for uniform torques
  CHECK(curve.final_eval.mean_return > baseline.mean_return + 500);
  CHECK(curve.updates == 5000);
}

TEST_CASE("the DDPG loop calls its hooks where documented and trains as train_ddpg does") {
  DdpgConfig c = isac::rl::pendulum_ddpg_config();
  c.actor_hidden = {8};
  c.critic_hidden = {8};
  c.batch_size = 4;
  isac::rl::TrainSettings s;
  s.steps = 450;
  s.warmup_steps = 200;
  s.eval_every = 150;
  s.eval_episodes = 1;
  s.seed = 9;
  isac::rl::Pendulum env, eval_env;
  const auto curve = isac::rl::train_ddpg(env, eval_env, c, s);

  // The same run through the loop directly, with hooks that count.
  isac::rl::Pendulum env2, eval_env2, demo_env;
  DdpgAgents agent(env2.observation_size(), env2.action_size(), c, 1, s.seed);
  Rng rngs[] = {Rng(s.seed, 1000)};
  Rng eval_rng(s.seed, 1001);
  isac::rl::Environment* envs[] = {&env2};
  isac::rl::DdpgLoopSettings loop;
  loop.steps = s.steps;
  loop.warmup_steps = s.warmup_steps;
  loop.eval_every = s.eval_every;
  loop.eval_after_warmup = true;
  int warmup_calls = 0, after_warmup_calls = 0;
  std::vector<long> eval_steps, episode_ends;
  std::vector<double> evals;
  isac::rl::DdpgLoopHooks hooks;
  hooks.warmup_action = [&](int agent, isac::rl::VectorRef<float>) {
    CHECK(agent == 0);
    ++warmup_calls;
    return false;  // uniform random, as train_ddpg
  };
  hooks.after_warmup = [&](DdpgAgents& a) {
    ++after_warmup_calls;
    CHECK(a.updates(0) == 0);
  };
  hooks.evaluate = [&](int, const isac::rl::Policy& greedy, long step) {
    eval_steps.push_back(step);
    evals.push_back(isac::rl::evaluate_policy(eval_env2, greedy, 1, eval_rng).mean_return);
  };
  hooks.episode_end = [&](int, long step, double) { episode_ends.push_back(step); };
  isac::rl::run_ddpg_loop(agent, envs, rngs, loop, hooks);
  CHECK(warmup_calls == 200);
  CHECK(after_warmup_calls == 1);
  CHECK(eval_steps == std::vector<long>{150, 200, 300, 450});
  CHECK(episode_ends == std::vector<long>{200, 400});  // Pendulum truncates at 200 steps
  CHECK(agent.updates(0) == 250);
  CHECK(curve.updates == 250);
  // train_ddpg evaluates at 150, 300 and 450 (no evaluation after the
  // warm-up); the first, within the same warm-up streams, must agree.
  REQUIRE(curve.eval_mean_return.size() == 3);
  CHECK(curve.eval_mean_return[0] == evals[0]);
  CHECK(curve.episode_end_step == std::vector<long>{200, 400});
}
