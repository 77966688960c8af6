#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

void svec_to_matrix(const Eigen::Ref<const Eigen::VectorXd>& v, int n,
                    Eigen::Ref<Eigen::MatrixXd> m) {
  int k = 0;
  for (int j = 0; j < n; ++j) {
    m(j, j) = v[k++];
    for (int i = j + 1; i < n; ++i) {
      const double value = v[k++] / kSqrt2;
      m(i, j) = value;
      m(j, i) = value;
    }
  }
}

void matrix_to_svec(const Eigen::Ref<const Eigen::MatrixXd>& m, int n,
                    Eigen::Ref<Eigen::VectorXd> v) {
  int k = 0;
  for (int j = 0; j < n; ++j) {
    v[k++] = m(j, j);
    for (int i = j + 1; i < n; ++i) v[k++] = m(i, j) * kSqrt2;
  }
}

Eigen::VectorXd hermitian_to_vector(const Eigen::Ref<const Eigen::MatrixXcd>& h) {
  const auto n = static_cast<int>(h.rows());
  Eigen::VectorXd z(n * n);
  hermitian_to_rows(h, n, z);
  return z;
}

}  // namespace isac::conic
