#include "solvers/conic/cone_derivative.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "solvers/conic/hermitian_basis.hpp"
#include "solvers/conic/hermitian_eigen.hpp"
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

// Eigen decompositions of a packed block and its projection
// Pi(X) = V diag(max(lambda, 0)) V^H, packed into `projected`, for any
// matrix type: fixed or dynamic size. (Eigen's
// coefficient-wise lazyProduct is slower than its blocked product even for
// small fixed-size complex matrices.)
template <class Matrix>
Eigen::VectorXd eigen_of(const Eigen::Ref<const Eigen::VectorXd>& z, int n,
                         Eigen::Matrix<typename Matrix::Scalar, -1, -1>& vectors,
                         Eigen::Ref<Eigen::VectorXd> projected) {
  Matrix m(n, n);
  constexpr bool complex = Eigen::NumTraits<typename Matrix::Scalar>::IsComplex;
  if constexpr (complex)
    vector_to_hermitian(z, n, m);
  else
    svec_to_matrix(z, n, m);
  // Order 2 in closed form (Eigen's computeDirect), every other order by
  // Eigen's QR iteration.
  Eigen::SelfAdjointEigenSolver<Matrix> eig;
  if constexpr (Matrix::RowsAtCompileTime == 2)
    eig.computeDirect(m);
  else
    eig.compute(m);
  const Matrix& v = eig.eigenvectors();
  const Matrix scaled = v * eig.eigenvalues().cwiseMax(0.0).asDiagonal();
  m.noalias() = scaled * v.adjoint();
  if constexpr (complex)
    hermitian_to_rows(m, n, projected);
  else
    matrix_to_svec(m, n, projected);
  vectors = v;
  return eig.eigenvalues();
}

// A real PSD block (svec rows): the beamforming's order-2 blocks with a
// fixed-size solver, every other order with the dynamic one (each further
// matrix type is one more solver for the compiler to instantiate; the
// derivative is evaluated once per Newton step, not per iteration).
Eigen::VectorXd decompose(const Eigen::Ref<const Eigen::VectorXd>& z, int n,
                          Eigen::MatrixXd& vectors, Eigen::Ref<Eigen::VectorXd> projected) {
  if (n == 2) return eigen_of<Eigen::Matrix2d>(z, n, vectors, projected);
  return eigen_of<Eigen::MatrixXd>(z, n, vectors, projected);
}

// A Hermitian block (psd_vector.hpp's rows): SmallHermitianEigen up to its
// largest order, Eigen's solver above it or should it fail.
Eigen::VectorXd decompose(const Eigen::Ref<const Eigen::VectorXd>& z, int n, HermitianBasis& basis,
                          Eigen::Ref<Eigen::VectorXd> projected) {
  SmallHermitianEigen eig;
  if (n <= SmallHermitianEigen::kMaxOrder && eig.compute(z, n)) {
    Eigen::VectorXd values(n);
    for (int k = 0; k < n; ++k) values[k] = eig.value(k);
    basis.assign(eig);
    eig.project_rows(z, projected);
    return values;
  }
  Eigen::MatrixXcd vectors;
  const Eigen::VectorXd values = eigen_of<Eigen::MatrixXcd>(z, n, vectors, projected);
  basis.assign(vectors);
  return values;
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
    psd_[k].values = decompose(z.segment(row, psd_rows(n)), n, psd_[k].vectors,
                               projected.segment(row, psd_rows(n)));
    psd_[k].weights = derivative_weights(psd_[k].values);
    row += psd_rows(n);
  }
  hpsd_.resize(cone.hpsd.size());
  for (std::size_t k = 0; k < cone.hpsd.size(); ++k) {
    const int n = cone.hpsd[k];
    hpsd_[k].values =
        decompose(z.segment(row, n * n), n, hpsd_[k].basis, projected.segment(row, n * n));
    hpsd_[k].weights = derivative_weights(hpsd_[k].values);
    row += n * n;
  }
}

// In the eigenbasis of a PSD block (the packed images V E V^H of the unit
// matrices E) the coordinates of a packed X are the packed V^H X V, and the
// weight of a coordinate is B's entry for its pair of eigenvectors. For a
// second-order cone on the boundary the eigenvectors of D Pi are (1, e) / sqrt2
// (weight 1), (-1, e) / sqrt2 (weight 0) and (0, f) for f orthogonal to e
// (weight (1 + t/r) / 2); a Householder reflection H with H e = -sign(e_1) e_1
// gives the f as its columns after the first.
namespace {

struct Householder {
  Eigen::VectorXd u;
  double factor = 0.0;
  explicit Householder(const Eigen::VectorXd& e) : u(e) {
    u[0] += e[0] >= 0.0 ? 1.0 : -1.0;
    factor = 2.0 / u.squaredNorm();
  }
  // H x (H is symmetric and its own inverse).
  void apply(Eigen::Ref<Eigen::VectorXd> x) const { x -= (factor * u.dot(x)) * u; }
};

}  // namespace

void DualConeDerivative::block_weights(int k, Eigen::VectorXd& out) const {
  const auto soc_count = static_cast<int>(soc_.size());
  const auto psd_count = static_cast<int>(psd_.size());
  if (k < soc_count) {
    const SocBlock& block = soc_[k];
    const int q = cone_.soc[k];
    if (block.kind != SocBlock::Kind::boundary) {
      out.setConstant(q, block.kind == SocBlock::Kind::identity ? 1.0 : 0.0);
      return;
    }
    out.setConstant(q, 0.5 * (1.0 + block.ratio));
    out[0] = 1.0;
    out[1] = 0.0;
    return;
  }
  if (k < soc_count + psd_count) {
    const Eigen::MatrixXd& b = psd_[k - soc_count].weights;
    const auto n = static_cast<int>(b.rows());
    out.resize(psd_rows(n));
    int row = 0;
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) out[row++] = b(i, j);
    return;
  }
  const Eigen::MatrixXd& b = hpsd_[k - soc_count - psd_count].weights;
  const auto n = static_cast<int>(b.rows());
  out.resize(n * n);
  int row = 0;
  for (int j = 0; j < n; ++j) {
    out[row++] = b(j, j);
    for (int i = j + 1; i < n; ++i, row += 2) out[row] = out[row + 1] = b(i, j);
  }
}

namespace {

// V' X V (into the eigenbasis) or V X V' (back) of one svec vector (a real
// PSD block), through two scratch matrices.
void congruence(const Eigen::MatrixXd& v, const Eigen::Ref<const Eigen::VectorXd>& in,
                Eigen::Ref<Eigen::VectorXd> out, bool into, Eigen::MatrixXd (&scratch)[2]) {
  const auto n = static_cast<int>(v.rows());
  // The beamforming's order-2 blocks: dynamic-size products of 2x2 matrices
  // cost several times their arithmetic in dispatch.
  if (n == 2) {
    const Eigen::Matrix2d w = v;
    const double off = in[1] / kSqrt2;
    Eigen::Matrix2d x;
    x << in[0], off, off, in[2];
    const Eigen::Matrix2d y =
        into ? Eigen::Matrix2d(w.transpose() * x * w) : Eigen::Matrix2d(w * x * w.transpose());
    out[0] = y(0, 0);
    out[1] = kSqrt2 * y(1, 0);
    out[2] = y(1, 1);
    return;
  }
  Eigen::MatrixXd& x = scratch[0];
  Eigen::MatrixXd& half = scratch[1];
  x.resize(n, n);
  svec_to_matrix(in, n, x);
  if (into) {
    half.noalias() = v.adjoint() * x;
    x.noalias() = half * v;
  } else {
    half.noalias() = v * x;
    x.noalias() = half * v.adjoint();
  }
  matrix_to_svec(x, n, out);
}

// The second-order cone's basis change of one vector.
void soc_change_basis(const Eigen::VectorXd& direction, const Eigen::Ref<const Eigen::VectorXd>& in,
                      Eigen::Ref<Eigen::VectorXd> out, bool into) {
  const auto q = in.size();
  const Householder reflection(direction);
  if (into) {
    Eigen::VectorXd x = in.tail(q - 1);
    const double along = direction.dot(x);
    reflection.apply(x);
    out[0] = (in[0] + along) / kSqrt2;
    out[1] = (along - in[0]) / kSqrt2;
    out.tail(q - 2) = x.tail(q - 2);
  } else {
    Eigen::VectorXd x(q - 1);
    x[0] = 0.0;
    x.tail(q - 2) = in.tail(q - 2);
    reflection.apply(x);
    out[0] = (in[0] - in[1]) / kSqrt2;
    out.tail(q - 1) = x + ((in[0] + in[1]) / kSqrt2) * direction;
  }
}

}  // namespace

bool DualConeDerivative::residual_coordinates(int k, Eigen::Ref<Eigen::VectorXd> out) const {
  const auto soc_count = static_cast<int>(soc_.size());
  const auto psd_count = static_cast<int>(psd_.size());
  if (k < soc_count) return false;
  out.setZero();
  // z = V diag(lambda) V^H and Pi(z) = V diag(max(lambda, 0)) V^H.
  if (k < soc_count + psd_count) {
    const Eigen::VectorXd& lambda = psd_[k - soc_count].values;
    const auto n = static_cast<int>(lambda.size());
    for (int j = 0, row = 0; j < n; row += n - j, ++j) out[row] = std::min(lambda[j], 0.0);
  } else {
    const Eigen::VectorXd& lambda = hpsd_[k - soc_count - psd_count].values;
    const auto n = static_cast<int>(lambda.size());
    for (int j = 0; j < n; ++j) out[j * (2 * n - j)] = std::min(lambda[j], 0.0);
  }
  return true;
}

void DualConeDerivative::change_basis(int k, const Eigen::Ref<const Eigen::MatrixXd>& in,
                                      Eigen::Ref<Eigen::MatrixXd> out, bool into) const {
  const auto soc_count = static_cast<int>(soc_.size());
  const auto psd_count = static_cast<int>(psd_.size());
  if (k < soc_count) {
    const SocBlock& block = soc_[k];
    if (block.kind != SocBlock::Kind::boundary) {
      out = in;
      return;
    }
    for (Eigen::Index j = 0; j < in.cols(); ++j)
      soc_change_basis(block.direction, in.col(j), out.col(j), into);
    return;
  }
  if (k < soc_count + psd_count)
    for (Eigen::Index j = 0; j < in.cols(); ++j)
      congruence(psd_[k - soc_count].vectors, in.col(j), out.col(j), into, real_scratch_);
  else
    for (Eigen::Index j = 0; j < in.cols(); ++j)
      hpsd_[k - soc_count - psd_count].basis.change(in.col(j), out.col(j), into);
}

}  // namespace isac::conic
