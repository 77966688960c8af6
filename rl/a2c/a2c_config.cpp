#include "rl/a2c/a2c_config.hpp"

#include <string>

namespace isac::rl {
namespace {

void require(bool ok, const std::string& key, const std::string& rule) {
  if (!ok) throw InvalidConfig("a2c: " + key + " " + rule);
}

}  // namespace

void A2cConfig::validate() const {
  require(!policy_hidden.empty() && !value_hidden.empty(), "hidden", "must list widths");
  for (int w : policy_hidden) require(w > 0, "policy_hidden", "widths must be positive");
  for (int w : value_hidden) require(w > 0, "value_hidden", "widths must be positive");
  require(environments > 0, "environments", "must be positive");
  require(rollout_steps > 0, "rollout_steps", "must be positive");
  require(gamma >= 0 && gamma <= 1, "gamma", "must be in [0, 1]");
  require(gae_lambda >= 0 && gae_lambda <= 1, "gae_lambda", "must be in [0, 1]");
  require(policy_lr > 0, "policy_lr", "must be positive");
  require(value_lr > 0, "value_lr", "must be positive");
  require(entropy_coef >= 0, "entropy_coef", "must be non-negative");
  require(value_coef > 0, "value_coef", "must be positive");
  require(max_grad_norm > 0, "max_grad_norm", "must be positive");
  require(reward_scale > 0, "reward_scale", "must be positive");
}

A2cConfig pendulum_a2c_config() {
  A2cConfig c;
  c.environments = 8;
  c.rollout_steps = 8;
  c.gamma = 0.9;
  c.gae_lambda = 0.9;
  c.policy_lr = 1e-3;
  c.value_lr = 1e-3;
  c.value_coef = 0.4;
  c.max_grad_norm = 0.5;
  c.log_std_init = -0.5;
  c.reward_scale = 0.1;
  return c;
}

}  // namespace isac::rl
