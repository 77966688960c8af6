#pragma once
// A2C hyperparameters (Mnih et al. 2016, synchronous variant). Defaults follow
// the common MLP settings; pendulum_a2c_config() gives the ones documented
// for Pendulum-v1 in docs/rl.md.
#include <vector>

#include "rl/ddpg/ddpg_config.hpp"  // InvalidConfig
#include "rl/nn/activation.hpp"

namespace isac::rl {

struct A2cConfig {
  std::vector<int> policy_hidden{64, 64};
  std::vector<int> value_hidden{64, 64};
  Activation hidden_activation = Activation::kTanh;
  int environments = 8;   // run in lock-step; one update per rollout
  int rollout_steps = 8;  // n of the n-step returns
  double gamma = 0.99;
  double gae_lambda = 1.0;  // 1: plain n-step returns; < 1: GAE(lambda)
  double policy_lr = 7e-4;
  double value_lr = 7e-4;
  double entropy_coef = 0.0;
  double value_coef = 0.5;
  double max_grad_norm = 0.5;  // global-norm clipping of each network's gradient
  double log_std_init = 0.0;
  double reward_scale = 1.0;  // rewards are multiplied by this for learning only
  bool normalize_advantage = false;

  void validate() const;  // throws InvalidConfig naming the key
};

A2cConfig pendulum_a2c_config();

}  // namespace isac::rl
