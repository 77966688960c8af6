#pragma once
// Exploration noise added to the deterministic policy's action: independent
// Gaussian, or Ornstein-Uhlenbeck (temporally correlated, Lillicrap et al.).
#include "rl/nn/rng.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

enum class NoiseKind { kGaussian, kOrnsteinUhlenbeck };

struct NoiseSettings {
  NoiseKind kind = NoiseKind::kGaussian;
  double sigma = 0.1;   // standard deviation, in units of the [-1, 1] action box
  double theta = 0.15;  // OU mean reversion rate
  double dt = 1e-2;     // OU time step
};

class ExplorationNoise {
 public:
  ExplorationNoise(const NoiseSettings& s, int size);
  void reset();  // start of an episode
  // Adds one noise sample to `action`.
  void perturb(Rng& rng, VectorRef<float> action);

 private:
  NoiseSettings s_;
  VectorX<double> state_;
};

}  // namespace isac::rl
