#include "rl/ddpg/exploration_noise.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace isac::rl {

NoiseSettings stationary_ou_noise(double sd, double theta) {
  if (!(theta > 0 && theta <= 1) || !(sd >= 0))
    throw std::invalid_argument("exploration noise: OU theta must be in (0, 1] and sd >= 0");
  NoiseSettings s;
  s.kind = NoiseKind::kOrnsteinUhlenbeck;
  s.theta = theta;
  s.dt = 1.0;
  s.sigma = sd * std::sqrt(theta * (2.0 - theta));
  return s;
}

ExplorationNoise::ExplorationNoise(const NoiseSettings& s, int size)
    : s_(s), state_(VectorX<double>::Zero(size)) {
  if (!s_.component_scale.empty() && static_cast<int>(s_.component_scale.size()) != size)
    throw std::invalid_argument("exploration noise: component_scale has " +
                                std::to_string(s_.component_scale.size()) + " entries for " +
                                std::to_string(size) + " action components");
}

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
    const double scale = s_.component_scale.empty() ? 1.0 : s_.component_scale[i];
    action[i] += static_cast<float>(scale * state_[i]);
  }
}

}  // namespace isac::rl
