#pragma once
// Exploration noise added to the deterministic policy's action: independent
// Gaussian, or Ornstein-Uhlenbeck (temporally correlated, Lillicrap et al.).
#include <vector>

#include "rl/nn/rng.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

enum class NoiseKind { kGaussian, kOrnsteinUhlenbeck };

struct NoiseSettings {
  NoiseKind kind = NoiseKind::kGaussian;
  double sigma = 0.1;   // standard deviation, in units of the [-1, 1] action box
  double theta = 0.15;  // OU mean reversion rate
  double dt = 1e-2;     // OU time step
  // Per action component, a factor on sigma (empty: 1 for all), for actions
  // whose components tolerate different amounts of exploration.
  std::vector<double> component_scale;
};

// Ornstein-Uhlenbeck noise in steps of one time unit (dt = 1) whose
// stationary standard deviation is `sd`: x' = (1 - theta) x + s N(0, 1) with
// s = sd sqrt(theta (2 - theta)), for theta in (0, 1]. Small theta gives
// exploration that holds a direction for about 1/theta steps.
NoiseSettings stationary_ou_noise(double sd, double theta);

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
