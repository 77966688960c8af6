#pragma once
// Greedy evaluation of a policy: mean and standard deviation of the
// undiscounted return over whole episodes.
#include <functional>

#include "rl/envs/environment.hpp"
#include "rl/learning_curve.hpp"

namespace isac::rl {

using Policy = std::function<void(const ConstVectorRef<float>& obs, VectorRef<float> action)>;

EvaluationResult evaluate_policy(Environment& env, const Policy& policy, int episodes, Rng& rng);

}  // namespace isac::rl
