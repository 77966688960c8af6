#pragma once
// Adam (Kingma & Ba 2015) on one flat parameter vector. The moment vectors
// are owned by the caller so that B agents keep theirs in one bank.
#include "rl/nn/kernels.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

template <class S>
struct AdamSettings {
  S learning_rate = S(1e-3);
  S beta1 = S(0.9);
  S beta2 = S(0.999);
  S epsilon = S(1e-8);
};

// The kernels' coefficients of step `step` with the constants of s.
template <class S>
kernels::AdamCoefficients adam_coefficients(const AdamSettings<S>& s, long step) {
  return {double(s.learning_rate), double(s.beta1), double(s.beta2), double(s.epsilon), step};
}

// One Adam step; `step` is 1 for the first update (bias correction).
template <class S>
void adam_step(const AdamSettings<S>& s, long step, VectorRef<S> params,
               const ConstVectorRef<S>& grads, VectorRef<S> m, VectorRef<S> v);

extern template void adam_step<float>(const AdamSettings<float>&, long, VectorRef<float>,
                                      const ConstVectorRef<float>&, VectorRef<float>,
                                      VectorRef<float>);
extern template void adam_step<double>(const AdamSettings<double>&, long, VectorRef<double>,
                                       const ConstVectorRef<double>&, VectorRef<double>,
                                       VectorRef<double>);

}  // namespace isac::rl
