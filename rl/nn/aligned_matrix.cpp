#include "rl/nn/aligned_matrix.hpp"

#include <algorithm>
#include <new>

namespace isac::rl {

template <class S>
AlignedMatrix<S>::AlignedMatrix(Eigen::Index rows, Eigen::Index cols) : rows_(rows), cols_(cols) {
  const std::size_t n = static_cast<std::size_t>(std::max<Eigen::Index>(rows * cols, 1));
  data_.reset(static_cast<S*>(::operator new[](n * sizeof(S), std::align_val_t{kKernelAlignment})));
  std::fill(data_.get(), data_.get() + n, S(0));
}

template <class S>
AlignedMatrix<S>::AlignedMatrix(const AlignedMatrix& other)
    : AlignedMatrix(other.rows_, other.cols_) {
  std::copy(other.data(), other.data() + rows_ * cols_, data());
}

template <class S>
AlignedMatrix<S>& AlignedMatrix<S>::operator=(const AlignedMatrix& other) {
  if (this == &other) return *this;
  if (rows_ * cols_ != other.rows_ * other.cols_ || !data_)
    *this = AlignedMatrix(other.rows_, other.cols_);
  rows_ = other.rows_;
  cols_ = other.cols_;
  std::copy(other.data(), other.data() + rows_ * cols_, data());
  return *this;
}

template <class S>
ParameterBank<S>::ParameterBank(std::size_t parameters, int agents) : parameters_(parameters) {
  const std::size_t per_line = kKernelAlignment / sizeof(S);
  const std::size_t padded = (parameters + per_line - 1) / per_line * per_line;
  storage_ = AlignedMatrix<S>(static_cast<Eigen::Index>(padded), agents);
}

template class AlignedMatrix<float>;
template class AlignedMatrix<double>;
template class ParameterBank<float>;
template class ParameterBank<double>;

}  // namespace isac::rl
