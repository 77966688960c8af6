#include "rl/ddpg/ddpg_trainer.hpp"

#include <chrono>

#include "rl/ddpg/ddpg_agents.hpp"
#include "rl/ddpg/ddpg_loop.hpp"
#include "rl/evaluate.hpp"

namespace isac::rl {

void TrainSettings::validate() const {
  if (steps <= 0) throw InvalidConfig("train: steps must be positive");
  if (warmup_steps < 0) throw InvalidConfig("train: warmup_steps must be non-negative");
  if (eval_every < 0) throw InvalidConfig("train: eval_every must be non-negative");
  if (eval_episodes <= 0) throw InvalidConfig("train: eval_episodes must be positive");
}

LearningCurve train_ddpg(Environment& env, Environment& eval_env, const DdpgConfig& config,
                         const TrainSettings& s) {
  s.validate();
  const auto start = std::chrono::steady_clock::now();
  DdpgAgents agent(env.observation_size(), env.action_size(), config, 1, s.seed);
  // Distinct streams from the agent's (which use ids 0..3 for agent 0).
  Rng env_rng[] = {Rng(s.seed, 1000)};
  Rng eval_rng(s.seed, 1001);
  Environment* envs[] = {&env};

  LearningCurve curve;
  curve.algorithm = "ddpg";
  DdpgLoopSettings loop;
  loop.steps = s.steps;
  loop.warmup_steps = s.warmup_steps;
  loop.eval_every = s.eval_every;
  DdpgLoopHooks hooks;
  hooks.episode_end = [&](int, long step, double episode_return) {
    curve.episode_end_step.push_back(step);
    curve.episode_return.push_back(episode_return);
  };
  hooks.evaluate = [&](int, const Policy& greedy, long step) {
    const EvaluationResult e = evaluate_policy(eval_env, greedy, s.eval_episodes, eval_rng);
    curve.eval_step.push_back(step);
    curve.eval_mean_return.push_back(e.mean_return);
    curve.eval_std_return.push_back(e.std_return);
    if (step == s.steps) curve.final_eval = e;
  };
  run_ddpg_loop(agent, envs, env_rng, loop, hooks);
  curve.environment_steps = s.steps;
  curve.updates = agent.updates(0);
  curve.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return curve;
}

}  // namespace isac::rl
