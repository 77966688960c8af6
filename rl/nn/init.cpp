#include "rl/nn/init.hpp"

#include <cmath>
#include <stdexcept>

namespace isac::rl {

template <class S>
void initialize_parameters(const MlpLayout& layout, Rng& rng, VectorRef<S> params,
                           double output_scale) {
  if (static_cast<std::size_t>(params.size()) != layout.parameter_count())
    throw std::invalid_argument("mlp: parameter vector has the wrong size");
  const auto& layers = layout.layers();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const LayerShape& l = layers[k];
    const double limit = l.activation == Activation::kRelu
                             ? std::sqrt(6.0 / l.inputs)
                             : std::sqrt(6.0 / (l.inputs + l.outputs));
    const double scale = k + 1 == layers.size() ? output_scale : 1.0;
    const std::size_t n = static_cast<std::size_t>(l.inputs) * l.outputs;
    for (std::size_t i = 0; i < n; ++i)
      params[l.weight_offset + i] = static_cast<S>(scale * rng.uniform(-limit, limit));
    for (int i = 0; i < l.outputs; ++i) params[l.bias_offset + i] = S(0);
  }
}

template void initialize_parameters<float>(const MlpLayout&, Rng&, VectorRef<float>, double);
template void initialize_parameters<double>(const MlpLayout&, Rng&, VectorRef<double>, double);

}  // namespace isac::rl
