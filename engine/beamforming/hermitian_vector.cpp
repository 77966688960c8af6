#include "engine/beamforming/hermitian_vector.hpp"

#include <cmath>

namespace isac::beamforming {

namespace {
const double kSqrt2 = std::sqrt(2.0);
}

void hvec_into(const model::CMatrix& a, Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Index n = a.rows();
  Eigen::Index k = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    out[k++] = a(j, j).real();
    for (Eigen::Index i = j + 1; i < n; ++i) {
      out[k++] = kSqrt2 * a(i, j).real();
      out[k++] = kSqrt2 * a(i, j).imag();
    }
  }
}

Eigen::VectorXd hvec(const model::CMatrix& a) {
  Eigen::VectorXd out(a.rows() * a.rows());
  hvec_into(a, out);
  return out;
}

model::CMatrix hmat(const Eigen::Ref<const Eigen::VectorXd>& rows, int n) {
  model::CMatrix a(n, n);
  int k = 0;
  for (int j = 0; j < n; ++j) {
    a(j, j) = rows[k++];
    for (int i = j + 1; i < n; ++i, k += 2) {
      a(i, j) = model::cdouble(rows[k], rows[k + 1]) / kSqrt2;
      a(j, i) = std::conj(a(i, j));
    }
  }
  return a;
}

}  // namespace isac::beamforming
