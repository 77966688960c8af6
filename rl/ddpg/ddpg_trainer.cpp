#include "rl/ddpg/ddpg_trainer.hpp"

#include <chrono>

#include "rl/ddpg/ddpg_agents.hpp"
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
  Rng env_rng(s.seed, 1000), eval_rng(s.seed, 1001);
  const Policy greedy = [&](const ConstVectorRef<float>& o, VectorRef<float> a) {
    agent.act(0, o, a);
  };

  LearningCurve curve;
  curve.algorithm = "ddpg";
  VectorX<float> obs(env.observation_size()), next(env.observation_size()),
      action(env.action_size());
  env.reset(env_rng, obs);
  agent.reset_noise(0);
  double episode_return = 0.0;
  for (long t = 1; t <= s.steps; ++t) {
    if (t <= s.warmup_steps)
      agent.random_action(0, action);
    else
      agent.explore(0, obs, action);
    const StepResult r = env.step(action, next);
    agent.remember(0, obs, action, r.reward, next, r.terminal);
    episode_return += r.reward;
    if (r.terminal || r.truncated) {
      curve.episode_end_step.push_back(t);
      curve.episode_return.push_back(episode_return);
      episode_return = 0.0;
      env.reset(env_rng, obs);
      agent.reset_noise(0);
    } else {
      obs = next;
    }
    if (t > s.warmup_steps) agent.update();
    if (s.eval_every > 0 && t % s.eval_every == 0 && t < s.steps) {
      const EvaluationResult e = evaluate_policy(eval_env, greedy, s.eval_episodes, eval_rng);
      curve.eval_step.push_back(t);
      curve.eval_mean_return.push_back(e.mean_return);
      curve.eval_std_return.push_back(e.std_return);
    }
  }
  curve.final_eval = evaluate_policy(eval_env, greedy, s.eval_episodes, eval_rng);
  curve.eval_step.push_back(s.steps);
  curve.eval_mean_return.push_back(curve.final_eval.mean_return);
  curve.eval_std_return.push_back(curve.final_eval.std_return);
  curve.environment_steps = s.steps;
  curve.updates = agent.updates(0);
  curve.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return curve;
}

}  // namespace isac::rl
