#pragma once
// Trains A2C with E environments in lock-step: each rollout takes T steps of
// every environment, then one update. Episodes that hit a time limit are
// bootstrapped with gamma V(final observation), as if they continued.
#include <cstdint>
#include <memory>
#include <vector>

#include "rl/a2c/a2c_config.hpp"
#include "rl/envs/environment.hpp"
#include "rl/learning_curve.hpp"

namespace isac::rl {

struct A2cTrainSettings {
  long steps = 1000000;     // environment steps summed over all environments
  long eval_every = 50000;  // 0: only the final evaluation
  int eval_episodes = 10;
  std::uint64_t seed = 0;
};

// envs.size() must equal config.environments.
LearningCurve train_a2c(const std::vector<std::unique_ptr<Environment>>& envs,
                        Environment& eval_env, const A2cConfig& config,
                        const A2cTrainSettings& settings);

}  // namespace isac::rl
