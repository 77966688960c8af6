#pragma once
// DDPG hyperparameters. The defaults are the UAV problem's (the paper's replay
// buffer 1600 and minibatch 32); pendulum_ddpg_config() gives the settings
// validated on Pendulum-v1 (docs/rl.md).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "rl/ddpg/exploration_noise.hpp"

namespace isac::rl {

// A bad hyperparameter; what() names the key.
class InvalidConfig : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct DdpgConfig {
  std::vector<int> actor_hidden{256, 256};
  std::vector<int> critic_hidden{256, 256};
  int replay_size = 1600;
  int batch_size = 32;
  double actor_lr = 1e-3;
  double critic_lr = 1e-3;
  double gamma = 0.99;
  double tau = 0.005;
  NoiseSettings noise;
  // Scale of the output layers' initial weights; small values start with a
  // near-zero policy and Q-function.
  double output_init_scale = 0.1;

  void validate() const;  // throws InvalidConfig naming the key
};

DdpgConfig pendulum_ddpg_config();

}  // namespace isac::rl
