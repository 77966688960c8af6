#pragma once
// Trains one DDPG agent on one environment with the DDPG loop (ddpg_loop.hpp,
// the loop the UAV trajectory step runs too): uniform random actions for the
// warm-up steps, then the noisy policy with one update per environment step,
// greedy evaluations every eval_every steps and at the end.
#include <cstdint>

#include "rl/ddpg/ddpg_config.hpp"
#include "rl/envs/environment.hpp"
#include "rl/learning_curve.hpp"

namespace isac::rl {

struct TrainSettings {
  long steps = 20000;
  long warmup_steps = 1000;  // random actions; updates start afterwards
  long eval_every = 2000;    // 0: only the final evaluation
  int eval_episodes = 10;
  std::uint64_t seed = 0;

  void validate() const;  // throws InvalidConfig naming the key
};

// env is trained on; eval_env (a separate instance) is used for evaluations.
LearningCurve train_ddpg(Environment& env, Environment& eval_env, const DdpgConfig& config,
                         const TrainSettings& settings);

}  // namespace isac::rl
