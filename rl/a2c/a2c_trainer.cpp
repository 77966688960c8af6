#include "rl/a2c/a2c_trainer.hpp"

#include <chrono>

#include "rl/a2c/a2c_agent.hpp"
#include "rl/evaluate.hpp"

namespace isac::rl {

LearningCurve train_a2c(const std::vector<std::unique_ptr<Environment>>& envs,
                        Environment& eval_env, const A2cConfig& config, const A2cTrainSettings& s) {
  config.validate();
  const int n_env = config.environments, horizon = config.rollout_steps;
  if (static_cast<int>(envs.size()) != n_env)
    throw InvalidConfig("a2c: environments does not match the number of environments given");
  if (s.steps <= 0) throw InvalidConfig("train: steps must be positive");
  if (s.eval_every < 0) throw InvalidConfig("train: eval_every must be non-negative");
  if (s.eval_episodes <= 0) throw InvalidConfig("train: eval_episodes must be positive");
  const auto start = std::chrono::steady_clock::now();
  const int obs_size = envs[0]->observation_size(), act_size = envs[0]->action_size();
  A2cAgent agent(obs_size, act_size, config, s.seed);
  Rng env_rng(s.seed, 1000), eval_rng(s.seed, 1001);
  const Policy greedy = [&](const ConstVectorRef<float>& o, VectorRef<float> a) {
    // The mean action, clipped to the box like the sampled ones.
    MatrixX<float> batch = o.replicate(1, n_env);
    a = agent.mean_action(batch).col(0).cwiseMax(-1.0f).cwiseMin(1.0f);
  };

  LearningCurve curve;
  curve.algorithm = "a2c";
  Rollout roll(obs_size, act_size, n_env, horizon);
  MatrixX<float> obs(obs_size, n_env), actions(act_size, n_env);
  VectorX<float> next(obs_size), clipped(act_size);
  std::vector<double> episode_return(n_env, 0.0);
  for (int e = 0; e < n_env; ++e) envs[e]->reset(env_rng, obs.col(e));

  const float scale = static_cast<float>(config.reward_scale);
  long t = 0, next_eval = s.eval_every;
  while (t < s.steps) {
    for (int k = 0; k < horizon; ++k) {
      agent.sample_actions(obs, actions);
      for (int e = 0; e < n_env; ++e) {
        const int j = k * n_env + e;
        roll.obs.col(j) = obs.col(e);
        roll.action.col(j) = actions.col(e);
        clipped = actions.col(e).cwiseMax(-1.0f).cwiseMin(1.0f);
        const StepResult r = envs[e]->step(clipped, next);
        episode_return[e] += r.reward;
        float reward = scale * static_cast<float>(r.reward);
        const bool ended = r.terminal || r.truncated;
        if (r.truncated && !r.terminal)
          reward += static_cast<float>(config.gamma) * agent.value(next.replicate(1, n_env))(0, 0);
        roll.reward(0, j) = reward;
        roll.done(0, j) = ended ? 1.0f : 0.0f;
        if (ended) {
          curve.episode_end_step.push_back(t + (k + 1) * n_env);
          curve.episode_return.push_back(episode_return[e]);
          episode_return[e] = 0.0;
          envs[e]->reset(env_rng, obs.col(e));
        } else {
          obs.col(e) = next;
        }
      }
    }
    roll.last_obs = obs;
    agent.update(roll);
    t += static_cast<long>(horizon) * n_env;
    if (s.eval_every > 0 && t >= next_eval && t < s.steps) {
      const EvaluationResult ev = evaluate_policy(eval_env, greedy, s.eval_episodes, eval_rng);
      curve.eval_step.push_back(t);
      curve.eval_mean_return.push_back(ev.mean_return);
      curve.eval_std_return.push_back(ev.std_return);
      next_eval += s.eval_every;
    }
  }
  curve.final_eval = evaluate_policy(eval_env, greedy, s.eval_episodes, eval_rng);
  curve.eval_step.push_back(t);
  curve.eval_mean_return.push_back(curve.final_eval.mean_return);
  curve.eval_std_return.push_back(curve.final_eval.std_return);
  curve.environment_steps = t;
  curve.updates = agent.updates();
  curve.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return curve;
}

}  // namespace isac::rl
