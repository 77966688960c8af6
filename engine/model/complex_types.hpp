#pragma once
#include <Eigen/Dense>
#include <complex>

namespace isac::model {

using cdouble = std::complex<double>;
using CVector = Eigen::VectorXcd;
using CMatrix = Eigen::MatrixXcd;

}  // namespace isac::model
