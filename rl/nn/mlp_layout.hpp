#pragma once
// Shape of a dense network and where each layer's weights sit in one flat
// parameter vector. Keeping all parameters of a network contiguous lets Adam,
// soft target updates and the B-agent storage work on plain vectors.
#include <cstddef>
#include <vector>

#include "rl/nn/activation.hpp"

namespace isac::rl {

struct LayerShape {
  int inputs = 0;
  int outputs = 0;
  Activation activation = Activation::kIdentity;
  std::size_t weight_offset = 0;  // W is outputs x inputs, column-major
  std::size_t bias_offset = 0;
};

class MlpLayout {
 public:
  // widths are the hidden widths followed by the output width; hidden layers
  // use `hidden`, the last layer uses `output`. Throws std::invalid_argument
  // for non-positive sizes.
  MlpLayout(int inputs, const std::vector<int>& widths, Activation hidden, Activation output);

  int inputs() const { return layers_.front().inputs; }
  int outputs() const { return layers_.back().outputs; }
  int max_width() const;
  std::size_t parameter_count() const { return parameter_count_; }
  const std::vector<LayerShape>& layers() const { return layers_; }
  // Multiply-adds of one forward pass for one sample.
  std::size_t forward_macs() const;

 private:
  std::vector<LayerShape> layers_;
  std::size_t parameter_count_ = 0;
};

}  // namespace isac::rl
