#pragma once
#include <Eigen/Dense>
#include <complex>

namespace isac::model {

using cdouble = std::complex<double>;
using CVector = Eigen::VectorXcd;
using CMatrix = Eigen::MatrixXcd;

// Re(x^H A x) for Hermitian A, without temporaries (hot in every slot).
template <typename Vec>
double hermitian_form(const CMatrix& a, const Vec& x) {
  double sum = 0;
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    cdouble ax = 0;
    for (Eigen::Index i = 0; i < a.rows(); ++i) ax += std::conj(x[i]) * a(i, j);
    sum += (ax * x[j]).real();
  }
  return sum;
}

}  // namespace isac::model
