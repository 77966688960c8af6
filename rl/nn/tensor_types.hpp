#pragma once
// Column-major Eigen aliases used throughout rl/. A minibatch is a matrix
// whose columns are samples, so every layer is one matrix product.
#include <Eigen/Core>

namespace isac::rl {

template <class S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using MatrixRef = Eigen::Ref<MatrixX<S>>;
template <class S>
using ConstMatrixRef = Eigen::Ref<const MatrixX<S>>;
template <class S>
using VectorRef = Eigen::Ref<VectorX<S>>;
template <class S>
using ConstVectorRef = Eigen::Ref<const VectorX<S>>;

}  // namespace isac::rl
