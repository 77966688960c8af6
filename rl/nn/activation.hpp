#pragma once
// Element-wise activations of dense layers. The backward pass is written in
// terms of the activation's output, which the forward pass keeps.
#include <string>

namespace isac::rl {

enum class Activation { kIdentity, kRelu, kTanh };

std::string to_string(Activation a);

}  // namespace isac::rl
