#include "rl/nn/adam.hpp"

#include "rl/nn/kernels.hpp"

namespace isac::rl {

template <class S>
void adam_step(const AdamSettings<S>& s, long step, VectorRef<S> params,
               const ConstVectorRef<S>& grads, VectorRef<S> m, VectorRef<S> v) {
  kernels::adam_step(adam_coefficients(s, step), static_cast<std::size_t>(params.size()),
                     params.data(), grads.data(), m.data(), v.data());
}

template void adam_step<float>(const AdamSettings<float>&, long, VectorRef<float>,
                               const ConstVectorRef<float>&, VectorRef<float>, VectorRef<float>);
template void adam_step<double>(const AdamSettings<double>&, long, VectorRef<double>,
                                const ConstVectorRef<double>&, VectorRef<double>,
                                VectorRef<double>);

}  // namespace isac::rl
