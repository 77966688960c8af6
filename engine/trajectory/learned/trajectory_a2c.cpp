#include <memory>
#include <stdexcept>

#include "engine/trajectory/learned/greedy_record.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "rl/a2c/a2c_trainer.hpp"

namespace isac::trajectory {
namespace {

// Synchronous A2C on rl_agents copies of the environment (one learner, its
// actors in lock-step, where DDPG trains a learner per copy); the values
// follow rl/'s validated Pendulum settings where the problem allows
// (docs/model.md §6.6).
constexpr int kRolloutSteps = 10;

rl::A2cConfig a2c_config(const LearnerSettings& s) {
  rl::A2cConfig c;
  c.policy_hidden = {s.hidden, s.hidden};
  c.value_hidden = {s.hidden, s.hidden};
  c.environments = s.agents;
  c.rollout_steps = kRolloutSteps;
  c.gamma = 0.99;
  c.gae_lambda = 0.95;
  c.policy_lr = 7e-4;
  c.value_lr = 7e-4;
  c.value_coef = 0.5;
  c.max_grad_norm = 0.5;
  c.log_std_init = -0.5;
  c.reward_scale = 0.1;  // slot sum rates of tens of bit/Hz; keeps values near 1
  c.normalize_advantage = true;
  return c;
}

}  // namespace

LearnedTrajectory learn_trajectory_a2c(const UavEnvironment& env, std::uint64_t seed,
                                       const LearnerSettings& s) {
  if (s.episodes <= 0 || s.evaluations <= 0 || s.agents <= 0)
    throw std::invalid_argument(
        "trajectory step: episodes, evaluations and agents must be positive");
  std::vector<std::unique_ptr<rl::Environment>> envs;
  for (int e = 0; e < s.agents; ++e) envs.push_back(std::make_unique<UavEnvironment>(env));
  UavEnvironment eval_env(env);
  GreedyRecord record(eval_env);
  rl::A2cTrainSettings t;
  t.steps = static_cast<long>(s.agents) * s.episodes * env.episode_length();
  const long rollout = static_cast<long>(s.agents) * kRolloutSteps;
  t.eval_every = std::max(rollout, t.steps / s.evaluations);
  t.eval_episodes = 1;
  t.seed = seed;
  rl::train_a2c(envs, record, a2c_config(s), t);
  return {record.best_trajectory(), record.best_score(), record.best_violations()};
}

}  // namespace isac::trajectory
