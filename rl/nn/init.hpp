#pragma once
// Weight initialisation from an explicit random stream: He (Kaiming) uniform
// for layers followed by ReLU, Xavier (Glorot) uniform otherwise; biases 0.
// The output layer may be scaled down (DDPG's small final layer keeps the
// initial policy and Q-values near zero).
#include "rl/nn/mlp_layout.hpp"
#include "rl/nn/rng.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

template <class S>
void initialize_parameters(const MlpLayout& layout, Rng& rng, VectorRef<S> params,
                           double output_scale = 1.0);

extern template void initialize_parameters<float>(const MlpLayout&, Rng&, VectorRef<float>, double);
extern template void initialize_parameters<double>(const MlpLayout&, Rng&, VectorRef<double>,
                                                   double);

}  // namespace isac::rl
