#include "rl/evaluate.hpp"

#include <cmath>
#include <stdexcept>

namespace isac::rl {

EvaluationResult evaluate_policy(Environment& env, const Policy& policy, int episodes, Rng& rng) {
  if (episodes <= 0) throw std::invalid_argument("evaluation: episodes must be positive");
  VectorX<float> obs(env.observation_size()), action(env.action_size());
  double sum = 0.0, sum_sq = 0.0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(rng, obs);
    double ret = 0.0;
    for (;;) {
      policy(obs, action);
      const StepResult r = env.step(action, obs);
      ret += r.reward;
      if (r.terminal || r.truncated) break;
    }
    sum += ret;
    sum_sq += ret * ret;
  }
  EvaluationResult out;
  out.episodes = episodes;
  out.mean_return = sum / episodes;
  out.std_return = std::sqrt(std::max(0.0, sum_sq / episodes - out.mean_return * out.mean_return));
  return out;
}

}  // namespace isac::rl
