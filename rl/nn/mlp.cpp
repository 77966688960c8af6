#include "rl/nn/mlp.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "rl/nn/kernels.hpp"

namespace isac::rl {
template <class S>
MlpWorkspace<S>::MlpWorkspace(const MlpLayout& layout, int batch) {
  if (batch <= 0) throw std::invalid_argument("mlp: workspace batch must be positive");
  input = AlignedMatrix<S>(layout.inputs(), batch);
  input_grad = AlignedMatrix<S>(layout.inputs(), batch);
  for (const auto& l : layout.layers()) {
    outputs.emplace_back(l.outputs, batch);
    deltas.emplace_back(l.outputs, batch);
  }
}

template <class S>
Eigen::Map<const MatrixX<S>> Mlp<S>::forward(const ConstVectorRef<S>& params,
                                             const ConstMatrixRef<S>& x,
                                             MlpWorkspace<S>& ws) const {
  if (x.rows() != layout_.inputs() || x.cols() != ws.batch())
    throw std::invalid_argument(
        "mlp: input is " + std::to_string(x.rows()) + "x" + std::to_string(x.cols()) +
        ", expected " + std::to_string(layout_.inputs()) + "x" + std::to_string(ws.batch()));
  ws.input.view() = x;
  const auto& layers = layout_.layers();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const AlignedMatrix<S>& in = l == 0 ? ws.input : ws.outputs[l - 1];
    const LayerShape& s = layers[l];
    kernels::dense_forward(params.data() + s.weight_offset, params.data() + s.bias_offset,
                           s.outputs, s.inputs, in.data(), ws.batch(), s.activation,
                           ws.outputs[l].data());
  }
  return std::as_const(ws.outputs.back()).view();
}

template <class S>
void Mlp<S>::backward_impl(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy,
                           MlpWorkspace<S>& ws, S* grads, bool want_input_grad) const {
  const auto& layers = layout_.layers();
  ws.deltas.back().view() = dy;
  for (std::size_t k = layers.size(); k-- > 0;) {
    const LayerShape& l = layers[k];
    const AlignedMatrix<S>& in = k == 0 ? ws.input : ws.outputs[k - 1];
    S* dx = k > 0 ? ws.deltas[k - 1].data() : want_input_grad ? ws.input_grad.data() : nullptr;
    kernels::dense_backward(params.data() + l.weight_offset, l.outputs, l.inputs, in.data(),
                            ws.outputs[k].data(), ws.batch(), l.activation, ws.deltas[k].data(),
                            grads ? grads + l.weight_offset : nullptr,
                            grads ? grads + l.bias_offset : nullptr, dx);
  }
}

template <class S>
void Mlp<S>::backward(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy,
                      MlpWorkspace<S>& ws, VectorRef<S> grads, bool want_input_grad) const {
  backward_impl(params, dy, ws, grads.data(), want_input_grad);
}

template <class S>
void Mlp<S>::backward_input(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy,
                            MlpWorkspace<S>& ws) const {
  backward_impl(params, dy, ws, nullptr, true);
}

template class MlpWorkspace<float>;
template class MlpWorkspace<double>;
template class Mlp<float>;
template class Mlp<double>;

}  // namespace isac::rl
