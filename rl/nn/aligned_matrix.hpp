#pragma once
// Storage for everything the training kernels read or write. Eigen's vector
// code takes a scalar path for elements before the first aligned address, and
// that path rounds differently (no FMA, different reduction order); buffers
// that all start on a 64-byte boundary therefore give bitwise identical
// results for the same data wherever they live, which is what makes agent b's
// result independent of B and of the thread count.
#include <cstddef>
#include <memory>

#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

inline constexpr std::size_t kKernelAlignment = 64;

template <class S>
class AlignedMatrix {
 public:
  AlignedMatrix() = default;
  AlignedMatrix(Eigen::Index rows, Eigen::Index cols);  // zero-filled
  AlignedMatrix(const AlignedMatrix& other);
  AlignedMatrix& operator=(const AlignedMatrix& other);
  AlignedMatrix(AlignedMatrix&&) noexcept = default;
  AlignedMatrix& operator=(AlignedMatrix&&) noexcept = default;

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  S* data() { return data_.get(); }
  const S* data() const { return data_.get(); }
  Eigen::Map<MatrixX<S>> view() { return {data_.get(), rows_, cols_}; }
  Eigen::Map<const MatrixX<S>> view() const { return {data_.get(), rows_, cols_}; }

 private:
  struct Free {
    void operator()(S* p) const { ::operator delete[](p, std::align_val_t{kKernelAlignment}); }
  };
  std::unique_ptr<S[], Free> data_;
  Eigen::Index rows_ = 0, cols_ = 0;
};

// One flat parameter vector per agent, agent b's vector starting on a 64-byte
// boundary (columns padded to a multiple of 64 bytes).
template <class S>
class ParameterBank {
 public:
  ParameterBank() = default;
  ParameterBank(std::size_t parameters, int agents);

  std::size_t parameters() const { return parameters_; }
  int agents() const { return static_cast<int>(storage_.cols()); }
  Eigen::Map<VectorX<S>> agent(int b) {
    return {storage_.data() + b * storage_.rows(), static_cast<Eigen::Index>(parameters_)};
  }
  Eigen::Map<const VectorX<S>> agent(int b) const {
    return {storage_.data() + b * storage_.rows(), static_cast<Eigen::Index>(parameters_)};
  }

 private:
  AlignedMatrix<S> storage_;  // padded rows x agents
  std::size_t parameters_ = 0;
};

extern template class AlignedMatrix<float>;
extern template class AlignedMatrix<double>;
extern template class ParameterBank<float>;
extern template class ParameterBank<double>;

}  // namespace isac::rl
