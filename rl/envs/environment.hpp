#pragma once
// The interface every learner trains against. Actions always live in the box
// [-1, 1]^action_size (the range of a tanh policy); each environment maps
// them to its own physical ranges. Observations are float, the networks' type.
#include "rl/nn/rng.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

struct StepResult {
  double reward = 0.0;
  bool terminal = false;   // a true end of the task: no bootstrapping past it
  bool truncated = false;  // a time limit: the episode ends, the value does not
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  // Starts an episode; randomness of the initial state comes from rng.
  virtual void reset(Rng& rng, VectorRef<float> observation) = 0;
  virtual StepResult step(const ConstVectorRef<float>& action, VectorRef<float> observation) = 0;
};

}  // namespace isac::rl
