#include "rl/ddpg/ddpg_config.hpp"

namespace isac::rl {
namespace {

void require(bool ok, const std::string& key, const std::string& rule) {
  if (!ok) throw InvalidConfig("ddpg: " + key + " " + rule);
}

void check_widths(const std::vector<int>& w, const std::string& key) {
  require(!w.empty(), key, "must list at least one hidden width");
  for (int x : w) require(x > 0, key, "widths must be positive");
}

}  // namespace

void DdpgConfig::validate() const {
  check_widths(actor_hidden, "actor_hidden");
  check_widths(critic_hidden, "critic_hidden");
  require(replay_size > 0, "replay_size", "must be positive");
  require(batch_size > 0, "batch_size", "must be positive");
  require(actor_lr > 0, "actor_lr", "must be positive");
  require(critic_lr > 0, "critic_lr", "must be positive");
  require(gamma >= 0 && gamma <= 1, "gamma", "must be in [0, 1]");
  require(tau > 0 && tau <= 1, "tau", "must be in (0, 1]");
  require(noise.sigma >= 0, "noise_sigma", "must be non-negative");
  require(noise.theta >= 0 && noise.dt > 0, "noise_theta", "and noise_dt must be valid");
  require(output_init_scale > 0, "output_init_scale", "must be positive");
}

DdpgConfig pendulum_ddpg_config() {
  DdpgConfig c;
  c.replay_size = 200000;
  c.batch_size = 256;
  c.actor_lr = 1e-3;
  c.critic_lr = 1e-3;
  c.gamma = 0.99;
  c.tau = 0.005;
  c.noise.kind = NoiseKind::kGaussian;
  c.noise.sigma = 0.1;
  return c;
}

}  // namespace isac::rl
