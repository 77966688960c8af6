#include "solvers/conic/cone_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

namespace {

// The weights B of a PSD block's derivative from its ascending eigenvalues.
Eigen::MatrixXd derivative_weights(const Eigen::VectorXd& lambda) {
  const auto n = lambda.size();
  Eigen::MatrixXd weights(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double li = lambda[i], lj = lambda[j];
      if (li > 0.0 && lj > 0.0)
        weights(i, j) = 1.0;
      else if (li <= 0.0 && lj <= 0.0)
        weights(i, j) = 0.0;
      else
        weights(i, j) = std::max(li, lj) / (std::abs(li) + std::abs(lj));
    }
  return weights;
}

// Pi(X) = V diag(max(lambda, 0)) V^H.
template <class Vectors>
Vectors positive_part(const Vectors& v, const Eigen::VectorXd& lambda) {
  return v * lambda.cwiseMax(0.0).asDiagonal() * v.adjoint();
}

// Eigen decompositions of a packed block: fixed-size solvers for the small
// orders of the beamforming problems (several times faster than the dynamic
// one there), the dynamic solver above.
template <class Matrix>
Eigen::VectorXd eigen_of(const Eigen::Ref<const Eigen::VectorXd>& z, int n,
                         Eigen::Matrix<typename Matrix::Scalar, -1, -1>& vectors) {
  Matrix m(n, n);
  if constexpr (Eigen::NumTraits<typename Matrix::Scalar>::IsComplex)
    vector_to_hermitian(z, n, m);
  else
    svec_to_matrix(z, n, m);
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(m);
  vectors = eig.eigenvectors();
  return eig.eigenvalues();
}

// Scalar double: a real PSD block (svec rows); std::complex<double>: a
// Hermitian one.
template <class Scalar>
Eigen::VectorXd decompose(const Eigen::Ref<const Eigen::VectorXd>& z, int n,
                          Eigen::Matrix<Scalar, -1, -1>& vectors) {
  switch (n) {
    case 2:
      return eigen_of<Eigen::Matrix<Scalar, 2, 2>>(z, n, vectors);
    case 3:
      return eigen_of<Eigen::Matrix<Scalar, 3, 3>>(z, n, vectors);
    case 4:
      return eigen_of<Eigen::Matrix<Scalar, 4, 4>>(z, n, vectors);
    default:
      return eigen_of<Eigen::Matrix<Scalar, -1, -1>>(z, n, vectors);
  }
}

}  // namespace

void DualConeDerivative::evaluate(const ConeSpec& cone, const Eigen::Ref<const Eigen::VectorXd>& z,
                                  Eigen::Ref<Eigen::VectorXd> projected) {
  cone_ = cone;
  projected = z;
  int row = cone.zero;  // K* is free on the zero cone's rows
  nonneg_active_.resize(cone.nonneg);
  for (int i = 0; i < cone.nonneg; ++i, ++row) {
    nonneg_active_[i] = z[row] > 0.0 ? 1.0 : 0.0;
    projected[row] = std::max(z[row], 0.0);
  }
  soc_.assign(cone.soc.size(), {});
  for (std::size_t k = 0; k < cone.soc.size(); ++k) {
    const int q = cone.soc[k];
    const double t = z[row];
    const Eigen::VectorXd x = z.segment(row + 1, q - 1);
    const double r = x.norm();
    SocBlock& block = soc_[k];
    if (r <= t) {
      block.kind = SocBlock::Kind::identity;
    } else if (r <= -t) {
      block.kind = SocBlock::Kind::zero;
      projected.segment(row, q).setZero();
    } else {
      block.kind = SocBlock::Kind::boundary;
      block.direction = x / r;
      block.ratio = t / r;
      const double half = 0.5 * (t + r);
      projected[row] = half;
      projected.segment(row + 1, q - 1) = half * block.direction;
    }
    row += q;
  }
  psd_.resize(cone.psd.size());
  for (std::size_t k = 0; k < cone.psd.size(); ++k) {
    const int n = cone.psd[k];
    const Eigen::VectorXd lambda = decompose(z.segment(row, psd_rows(n)), n, psd_[k].vectors);
    psd_[k].weights = derivative_weights(lambda);
    matrix_to_svec(positive_part(psd_[k].vectors, lambda), n, projected.segment(row, psd_rows(n)));
    row += psd_rows(n);
  }
  hpsd_.resize(cone.hpsd.size());
  for (std::size_t k = 0; k < cone.hpsd.size(); ++k) {
    const int n = cone.hpsd[k];
    const Eigen::VectorXd lambda = decompose(z.segment(row, n * n), n, hpsd_[k].vectors);
    hpsd_[k].weights = derivative_weights(lambda);
    hermitian_to_rows(positive_part(hpsd_[k].vectors, lambda), n, projected.segment(row, n * n));
    row += n * n;
  }
}

void DualConeDerivative::apply_soc(std::size_t k, const Eigen::Ref<const Eigen::VectorXd>& dz,
                                   Eigen::Ref<Eigen::VectorXd> out) const {
  const SocBlock& block = soc_[k];
  const auto q = dz.size();
  if (block.kind == SocBlock::Kind::identity) {
    out = dz;
  } else if (block.kind == SocBlock::Kind::zero) {
    out.setZero();
  } else {
    const double dt = dz[0];
    const auto dx = dz.tail(q - 1);
    const double along = block.direction.dot(dx);
    out[0] = 0.5 * (dt + along);
    out.tail(q - 1) = 0.5 * (dt * block.direction + (1.0 + block.ratio) * dx -
                             block.ratio * along * block.direction);
  }
}

int DualConeDerivative::block_count() const {
  return static_cast<int>(soc_.size() + psd_.size() + hpsd_.size());
}

void DualConeDerivative::dense_block(int k, Eigen::MatrixXd& out) const {
  const auto soc_count = static_cast<int>(soc_.size());
  const auto psd_count = static_cast<int>(psd_.size());
  if (k < soc_count) {
    const int q = cone_.soc[k];
    out.resize(q, q);
    // Column by column through the block product: q is small next to the
    // PSD blocks, and the formula then lives in apply_soc alone.
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(q);
    for (int j = 0; j < q; ++j) {
      unit[j] = 1.0;
      apply_soc(k, unit, out.col(j));
      unit[j] = 0.0;
    }
    return;
  }
  // P = W diag(beta) W' with W the packed images V E V^H of the unit
  // matrices E of the eigenbasis (an orthonormal basis) and beta their
  // weights B.
  Eigen::MatrixXd basis;
  Eigen::VectorXd beta;
  if (k < soc_count + psd_count) {
    const RealBlock& block = psd_[k - soc_count];
    const auto n = static_cast<int>(block.vectors.rows());
    basis.resize(psd_rows(n), psd_rows(n));
    beta.resize(psd_rows(n));
    Eigen::MatrixXd image(n, n);
    int column = 0;
    for (int l = 0; l < n; ++l)
      for (int i = l; i < n; ++i, ++column) {
        const auto vi = block.vectors.col(i), vl = block.vectors.col(l);
        image = i == l ? Eigen::MatrixXd(vi * vi.transpose())
                       : Eigen::MatrixXd((vi * vl.transpose() + vl * vi.transpose()) / kSqrt2);
        matrix_to_svec(image, n, basis.col(column));
        beta[column] = block.weights(i, l);
      }
  } else {
    const ComplexBlock& block = hpsd_[k - soc_count - psd_count];
    const auto n = static_cast<int>(block.vectors.rows());
    basis.resize(n * n, n * n);
    beta.resize(n * n);
    Eigen::MatrixXcd image(n, n);
    const std::complex<double> i_unit(0.0, 1.0);
    int column = 0;
    for (int l = 0; l < n; ++l)
      for (int i = l; i < n; ++i) {
        const auto vi = block.vectors.col(i), vl = block.vectors.col(l);
        if (i == l) {
          image = vi * vi.adjoint();
          hermitian_to_rows(image, n, basis.col(column));
          beta[column++] = block.weights(i, l);
          continue;
        }
        const Eigen::MatrixXcd outer = vi * vl.adjoint();
        image = (outer + outer.adjoint()) / kSqrt2;
        hermitian_to_rows(image, n, basis.col(column));
        beta[column++] = block.weights(i, l);
        image = i_unit * (outer - outer.adjoint()) / kSqrt2;
        hermitian_to_rows(image, n, basis.col(column));
        beta[column++] = block.weights(i, l);
      }
  }
  out.noalias() = basis * beta.asDiagonal() * basis.transpose();
}

}  // namespace isac::conic
