#pragma once
// Packing of symmetric matrices into the scaled lower-triangle vectors the PSD
// cone rows hold (see cones.hpp).
#include <complex>

#include <Eigen/Core>

namespace isac::conic {

inline constexpr double kSqrt2 = 1.41421356237309504880;

// Index of entry (i, j), i >= j, of an order-n block inside its rows.
constexpr int svec_index(int n, int i, int j) {
  return j * n - j * (j - 1) / 2 + (i - j);
}

// Fills the full symmetric matrix m (n x n) from the packed vector v.
void svec_to_matrix(const Eigen::Ref<const Eigen::VectorXd>& v, int n,
                    Eigen::Ref<Eigen::MatrixXd> m);
// Packs the lower triangle of the symmetric matrix m into v.
void matrix_to_svec(const Eigen::Ref<const Eigen::MatrixXd>& m, int n,
                    Eigen::Ref<Eigen::VectorXd> v);
// The n^2 rows of a Hermitian PSD block (cones.hpp) holding the n x n
// Hermitian matrix h (its lower triangle is read).
Eigen::VectorXd hermitian_to_vector(const Eigen::Ref<const Eigen::MatrixXcd>& h);

// Templates over the matrix type, so that the fixed-size blocks of the
// projections keep fixed-size loops.
template <class Matrix>
void vector_to_hermitian(const Eigen::Ref<const Eigen::VectorXd>& z, int n, Matrix& h) {
  int k = 0;
  for (int j = 0; j < n; ++j) {
    h(j, j) = z[k++];
    for (int i = j + 1; i < n; ++i, k += 2) {
      h(i, j) = std::complex<double>(z[k], z[k + 1]) / kSqrt2;
      h(j, i) = std::conj(h(i, j));
    }
  }
}

template <class Matrix>
void hermitian_to_rows(const Matrix& h, int n, Eigen::Ref<Eigen::VectorXd> z) {
  int k = 0;
  for (int j = 0; j < n; ++j) {
    z[k++] = h(j, j).real();
    for (int i = j + 1; i < n; ++i, k += 2) {
      z[k] = kSqrt2 * h(i, j).real();
      z[k + 1] = kSqrt2 * h(i, j).imag();
    }
  }
}

}  // namespace isac::conic
