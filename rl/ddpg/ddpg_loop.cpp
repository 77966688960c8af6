#include "rl/ddpg/ddpg_loop.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace isac::rl {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

void DdpgLoopSettings::validate() const {
  if (steps <= 0) throw InvalidConfig("train: steps must be positive");
  if (warmup_steps < 0) throw InvalidConfig("train: warmup_steps must be non-negative");
  if (eval_every < 0) throw InvalidConfig("train: eval_every must be non-negative");
  if (threads <= 0) throw InvalidConfig("train: threads must be positive");
  if (!(reward_scale > 0)) throw InvalidConfig("train: reward_scale must be positive");
}

void run_ddpg_loop(DdpgAgents& agents, std::span<Environment* const> envs, std::span<Rng> rngs,
                   const DdpgLoopSettings& s, const DdpgLoopHooks& hooks, DdpgLoopTiming* timing) {
  s.validate();
  const int count = agents.agents();
  if (static_cast<int>(envs.size()) != count || static_cast<int>(rngs.size()) != count)
    throw InvalidConfig("train: one environment and one Rng per agent, got " +
                        std::to_string(envs.size()) + " and " + std::to_string(rngs.size()) +
                        " for " + std::to_string(count) + " agents");
  const int obs_size = agents.observation_size(), act_size = agents.action_size();
  for (const Environment* e : envs)
    if (!e || e->observation_size() != obs_size || e->action_size() != act_size)
      throw InvalidConfig("train: an environment does not fit the agents");
  DdpgLoopTiming t;
  agents.set_threads(s.threads);
  MatrixX<float> obs(obs_size, count), next(obs_size, count), action(act_size, count);
  std::vector<Environment*> episode_env(count);
  std::vector<double> episode_return(count, 0.0);
  // An ended episode's environment is reset right before the next step, so
  // that evaluations in between may use it (the UAV record wraps it).
  std::vector<char> ended(count, 1);
  const auto start_episode = [&](int b, bool warmup) {
    episode_env[b] = warmup && hooks.warmup_environment ? &hooks.warmup_environment(b) : envs[b];
    episode_env[b]->reset(rngs[b], obs.col(b));
    agents.reset_noise(b);
    episode_return[b] = 0.0;
    ended[b] = 0;
  };

  const auto evaluate_all = [&](long step) {
    if (!hooks.evaluate) return;
    const auto eval_start = Clock::now();
#pragma omp parallel for num_threads(s.threads) schedule(static) if (s.threads > 1)
    for (int b = 0; b < count; ++b) {
      const Policy greedy = [&agents, b](const ConstVectorRef<float>& o, VectorRef<float> a) {
        agents.act(b, o, a);
      };
      hooks.evaluate(b, greedy, step);
    }
    t.env_s += seconds_since(eval_start);
  };

  for (long step = 1; step <= s.steps; ++step) {
    const bool warmup = step <= s.warmup_steps;
    const auto step_start = Clock::now();
    // Agents and environments are independent: their order and thread do
    // not matter.
#pragma omp parallel for num_threads(s.threads) schedule(static) if (s.threads > 1)
    for (int b = 0; b < count; ++b) {
      if (ended[b]) start_episode(b, warmup);
      if (!warmup)
        agents.explore(b, obs.col(b), action.col(b));
      else if (!hooks.warmup_action || !hooks.warmup_action(b, action.col(b)))
        agents.random_action(b, action.col(b));
      const StepResult r = episode_env[b]->step(action.col(b), next.col(b));
      agents.remember(b, obs.col(b), action.col(b), s.reward_scale * r.reward, next.col(b),
                      r.terminal);
      episode_return[b] += r.reward;
      if (r.terminal || r.truncated) {
        if (hooks.episode_end) hooks.episode_end(b, step, episode_return[b]);
        ended[b] = 1;
      } else {
        obs.col(b) = next.col(b);
      }
    }
    t.env_s += seconds_since(step_start);
    const auto update_start = Clock::now();
    if (!warmup) agents.update();
    if (step == s.warmup_steps && hooks.after_warmup) hooks.after_warmup(agents);
    t.update_s += seconds_since(update_start);
    const bool periodic = s.eval_every > 0 && step % s.eval_every == 0;
    if ((step == s.warmup_steps && s.eval_after_warmup) || periodic || step == s.steps)
      evaluate_all(step);
  }
  if (timing) {
    timing->update_s += t.update_s;
    timing->env_s += t.env_s;
  }
}

}  // namespace isac::rl
