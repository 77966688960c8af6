#include "rl/nn/mlp_layout.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace isac::rl {

MlpLayout::MlpLayout(int inputs, const std::vector<int>& widths, Activation hidden,
                     Activation output) {
  if (inputs <= 0) throw std::invalid_argument("mlp: input size must be positive");
  if (widths.empty()) throw std::invalid_argument("mlp: needs at least one layer");
  int fan_in = inputs;
  for (std::size_t l = 0; l < widths.size(); ++l) {
    if (widths[l] <= 0)
      throw std::invalid_argument("mlp: layer " + std::to_string(l) + " width must be positive");
    LayerShape s;
    s.inputs = fan_in;
    s.outputs = widths[l];
    s.activation = l + 1 == widths.size() ? output : hidden;
    s.weight_offset = parameter_count_;
    parameter_count_ += static_cast<std::size_t>(s.inputs) * s.outputs;
    s.bias_offset = parameter_count_;
    parameter_count_ += static_cast<std::size_t>(s.outputs);
    layers_.push_back(s);
    fan_in = widths[l];
  }
}

int MlpLayout::max_width() const {
  int w = inputs();
  for (const auto& l : layers_) w = std::max(w, l.outputs);
  return w;
}

std::size_t MlpLayout::forward_macs() const {
  std::size_t n = 0;
  for (const auto& l : layers_) n += static_cast<std::size_t>(l.inputs) * l.outputs;
  return n;
}

}  // namespace isac::rl
