#include "rl/ddpg/exploration_noise.hpp"

#include <cmath>

namespace isac::rl {

ExplorationNoise::ExplorationNoise(const NoiseSettings& s, int size)
    : s_(s), state_(VectorX<double>::Zero(size)) {}

void ExplorationNoise::reset() {
  state_.setZero();
}

void ExplorationNoise::perturb(Rng& rng, VectorRef<float> action) {
  for (Eigen::Index i = 0; i < state_.size(); ++i) {
    if (s_.kind == NoiseKind::kGaussian) {
      state_[i] = s_.sigma * rng.normal();
    } else {
      state_[i] += -s_.theta * state_[i] * s_.dt + s_.sigma * std::sqrt(s_.dt) * rng.normal();
    }
    action[i] += static_cast<float>(state_[i]);
  }
}

}  // namespace isac::rl
