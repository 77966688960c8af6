#pragma once
// A dense network evaluated over a minibatch. The network object holds only
// the shape; parameters live in a flat vector owned by the caller (one column
// of a B-agent parameter bank), and activations in a workspace allocated once
// for a fixed batch size, so forward and backward never allocate.
#include <vector>

#include "rl/nn/aligned_matrix.hpp"
#include "rl/nn/mlp_layout.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

template <class S>
class MlpWorkspace {
 public:
  MlpWorkspace(const MlpLayout& layout, int batch);
  int batch() const { return static_cast<int>(input.cols()); }

  AlignedMatrix<S> input;                 // inputs x batch, copied by forward
  std::vector<AlignedMatrix<S>> outputs;  // per layer, after activation
  std::vector<AlignedMatrix<S>> deltas;   // per layer, dL/d(pre-activation)
  AlignedMatrix<S> input_grad;            // inputs x batch
};

template <class S>
class Mlp {
 public:
  explicit Mlp(MlpLayout layout) : layout_(std::move(layout)) {}
  const MlpLayout& layout() const { return layout_; }
  std::size_t parameter_count() const { return layout_.parameter_count(); }

  // Returns the network output (outputs x batch), stored in ws. x must have
  // ws.batch() columns.
  Eigen::Map<const MatrixX<S>> forward(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& x,
                                       MlpWorkspace<S>& ws) const;
  // Backward pass of the last forward with ws: dy = dL/d(output). Writes the
  // parameter gradient (same layout as params) and, if want_input_grad, fills
  // ws.input_grad with dL/dx.
  void backward(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy, MlpWorkspace<S>& ws,
                VectorRef<S> grads, bool want_input_grad) const;
  // dL/dx only (no parameter gradient), into ws.input_grad.
  void backward_input(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy,
                      MlpWorkspace<S>& ws) const;

 private:
  void backward_impl(const ConstVectorRef<S>& params, const ConstMatrixRef<S>& dy,
                     MlpWorkspace<S>& ws, S* grads, bool want_input_grad) const;

  MlpLayout layout_;
};

extern template class MlpWorkspace<float>;
extern template class MlpWorkspace<double>;
extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace isac::rl
