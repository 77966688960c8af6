#include "solvers/conic/cones.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "solvers/conic/hermitian_eigen.hpp"
#include "solvers/conic/hpsd_closed_form.hpp"
#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

int ConeSpec::dim() const {
  std::int64_t rows = std::int64_t{zero} + nonneg;
  for (int q : soc) rows += q;
  for (int n : psd) rows += psd_rows(n);
  for (int n : hpsd) rows += std::int64_t{n} * n;
  if (rows > std::numeric_limits<int>::max())
    throw std::invalid_argument("the cone has " + std::to_string(rows) +
                                " rows, more than the solver's int row index allows (" +
                                std::to_string(std::numeric_limits<int>::max()) + ")");
  return static_cast<int>(rows);
}

void ConeSpec::validate() const {
  if (zero < 0) throw std::invalid_argument("cone.zero must be >= 0, got " + std::to_string(zero));
  if (nonneg < 0)
    throw std::invalid_argument("cone.nonneg must be >= 0, got " + std::to_string(nonneg));
  for (std::size_t i = 0; i < soc.size(); ++i)
    if (soc[i] < 1)
      throw std::invalid_argument("cone.soc[" + std::to_string(i) + "] must be >= 1, got " +
                                  std::to_string(soc[i]));
  for (std::size_t i = 0; i < psd.size(); ++i)
    if (psd[i] < 1)
      throw std::invalid_argument("cone.psd[" + std::to_string(i) + "] must be >= 1, got " +
                                  std::to_string(psd[i]));
  for (std::size_t i = 0; i < hpsd.size(); ++i)
    if (hpsd[i] < 1)
      throw std::invalid_argument("cone.hpsd[" + std::to_string(i) + "] must be >= 1, got " +
                                  std::to_string(hpsd[i]));
  dim();  // throws when the rows exceed the int row index
}

namespace {
int largest_psd_block(const ConeSpec& cone) {
  int largest = 0;
  for (int n : cone.psd) largest = std::max(largest, n);
  return largest;
}
}  // namespace

// The eigen solver is built in place: assigning a sized but never-computed
// SelfAdjointEigenSolver reads its uninitialized `info` (UBSan reports it).
ConeWorkspace::ConeWorkspace(const ConeSpec& cone)
    : eigen_(largest_psd_block(cone) >= kLapackMinOrder ? largest_psd_block(cone) : 0),
      lapack_(largest_psd_block(cone) >= kLapackMinOrder ? largest_psd_block(cone) : 0) {
  const int largest = largest_psd_block(cone);
  // Start each block on the positive side: SDP solutions are often low rank.
  hints_.assign(cone.psd.size() + 1, 0);
  matrix_.resize(largest, largest);
  scratch_.resize(largest, largest);
  factor_.resize(largest, largest);
  values_.resize(largest);
}

void project_soc(Eigen::Ref<Eigen::VectorXd> z) {
  const double t = z[0];
  const double norm_x = z.tail(z.size() - 1).norm();
  if (norm_x <= t) return;
  if (norm_x <= -t) {
    z.setZero();
    return;
  }
  const double half = 0.5 * (t + norm_x);
  z[0] = half;
  z.tail(z.size() - 1) *= half / norm_x;
}

namespace {

// The 2x2 case in closed form (shared with the Hermitian one).
void project_psd2(Eigen::Ref<Eigen::VectorXd> z) {
  const Psd2Projection p = psd2_projection(z[0], std::abs(z[1]) / kSqrt2, z[2]);
  if (p.factor == 1.0 && p.shift == 0.0) return;
  z[0] = p.factor * (z[0] - p.shift);
  z[1] *= p.factor;
  z[2] = p.factor * (z[2] - p.shift);
}

}  // namespace

namespace {

// Eigenvalues come sorted ascending. Returns how many are negative; when the
// answer makes the projection trivial (none: z is already in the cone; all:
// it projects to zero) it is applied to z here, and the caller stops.
template <class Values>
int leading_negatives(const Values& lambda, int n, Eigen::Ref<Eigen::VectorXd> z, bool& done) {
  int negatives = 0;
  while (negatives < n && lambda[negatives] < 0.0) ++negatives;
  done = negatives == 0 || negatives == n;
  if (negatives == n) z.setZero();
  return negatives;
}

// Rebuilds the projection from an eigen decomposition of m (n x n) into z,
// from the smaller eigenspace: X+ = X - X- when few eigenvalues are negative,
// as a symmetric rank-k update (only lower triangles are read).
template <class Values, class Vectors, class Mat>
void rebuild(const Values& lambda, const Vectors& v, const Mat& m, int n,
             Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work) {
  bool done = false;
  const int negatives = leading_negatives(lambda, n, z, done);
  if (done) return;
  const int positives = n - negatives;
  auto out = work.scratch().topLeftCorner(n, n);
  auto factor = work.factor().topLeftCorner(n, std::min(negatives, positives));
  if (negatives <= positives) {
    factor = v.leftCols(negatives) * (-lambda.head(negatives)).cwiseSqrt().asDiagonal();
    out.template triangularView<Eigen::Lower>() = m;
  } else {
    factor = v.rightCols(positives) * lambda.tail(positives).cwiseSqrt().asDiagonal();
    out.template triangularView<Eigen::Lower>().setZero();
  }
  out.template selfadjointView<Eigen::Lower>().rankUpdate(factor, 1.0);
  matrix_to_svec(out, n, z);
}

// Orders 3 to kLapackMinOrder - 1 (SDPLIB's and exported problems' small
// blocks): an eigen solver of fixed size for the orders where that is
// measurably faster (bench_psd; docs/experiments-log.md, "Conic solver: tried
// and not kept"), one on stack matrices bounded at kLapackMinOrder - 1 for
// the others. Each fixed size is one more
// solver for the compiler to instantiate, the larger ones the costliest,
// above all under the sanitizers.
template <class Matrix>
void project_small(Eigen::Ref<Eigen::VectorXd> z, int n, ConeWorkspace& work) {
  Matrix m(n, n);
  svec_to_matrix(z, n, m);
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(m);
  rebuild(eig.eigenvalues(), eig.eigenvectors(), m, n, z, work);
}

}  // namespace

namespace {

void project_psd_block(Eigen::Ref<Eigen::VectorXd> z, int n, ConeWorkspace& work, int block) {
  switch (n) {
    case 1:
      z[0] = std::max(z[0], 0.0);
      return;
    case 2:
      project_psd2(z);
      return;
    case 3:
      project_small<Eigen::Matrix3d>(z, n, work);
      return;
    case 4:
      project_small<Eigen::Matrix4d>(z, n, work);
      return;
    default:
      break;
  }
  if (n < kLapackMinOrder) {
    project_small<SmallSymmetricMatrix>(z, n, work);
    return;
  }
  if (work.lapack().project(z, n, work.positives_hint(block))) return;
  auto m = work.matrix().topLeftCorner(n, n);
  svec_to_matrix(z, n, m);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eig = work.eigen_solver();
  eig.compute(m);
  rebuild(eig.eigenvalues(), eig.eigenvectors(), m, n, z, work);
}

}  // namespace

void project_psd(Eigen::Ref<Eigen::VectorXd> z, int n, ConeWorkspace& work) {
  project_psd_block(z, n, work, std::numeric_limits<int>::max());
}

namespace {

// Orders above SmallHermitianEigen's, and its fallback.
void project_hermitian(Eigen::Ref<Eigen::VectorXd> z, int n) {
  using Matrix = Eigen::MatrixXcd;
  Matrix h(n, n);
  vector_to_hermitian(z, n, h);
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(h);
  const auto& lambda = eig.eigenvalues();
  bool done = false;
  const int negatives = leading_negatives(lambda, n, z, done);
  if (done) return;
  const int positives = n - negatives;
  Matrix out(n, n);
  if (negatives <= positives) {
    const auto v = eig.eigenvectors().leftCols(negatives);
    out = h - v * lambda.head(negatives).asDiagonal() * v.adjoint();
  } else {
    const auto v = eig.eigenvectors().rightCols(positives);
    out = v * lambda.tail(positives).asDiagonal() * v.adjoint();
  }
  hermitian_to_rows(out, n, z);
}

}  // namespace

void project_hpsd(Eigen::Ref<Eigen::VectorXd> z, int n) {
  if (n == 1) {
    z[0] = std::max(z[0], 0.0);
    return;
  }
  if (n == 2) {
    project_hpsd2_closed(z);
    return;
  }
  if (n == 3 && project_hpsd3_closed(z)) return;
  if (n <= SmallHermitianEigen::kMaxOrder) {
    SmallHermitianEigen eig;
    if (eig.project(z, n, z)) return;
  }
  project_hermitian(z, n);
}

namespace {

template <class Zero>
void project_all(const ConeSpec& cone, Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work,
                 Zero zero_rows) {
  int row = 0;
  zero_rows(z.segment(0, cone.zero));
  row += cone.zero;
  for (int i = 0; i < cone.nonneg; ++i, ++row) z[row] = std::max(z[row], 0.0);
  for (int q : cone.soc) {
    project_soc(z.segment(row, q));
    row += q;
  }
  for (std::size_t b = 0; b < cone.psd.size(); ++b) {
    const auto rows = static_cast<int>(psd_rows(cone.psd[b]));
    project_psd_block(z.segment(row, rows), cone.psd[b], work, static_cast<int>(b));
    row += rows;
  }
  for (int n : cone.hpsd) {
    project_hpsd(z.segment(row, n * n), n);
    row += n * n;
  }
}

}  // namespace

void project_dual_cone(const ConeSpec& cone, Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work) {
  project_all(cone, z, work, [](auto) {});
}

void project_cone(const ConeSpec& cone, Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work) {
  project_all(cone, z, work, [](auto seg) { seg.setZero(); });
}

bool in_cone(const ConeSpec& cone, const Eigen::Ref<const Eigen::VectorXd>& s, double tol) {
  Eigen::VectorXd p = s;
  ConeWorkspace work(cone);
  project_cone(cone, p, work);
  return (p - s).lpNorm<Eigen::Infinity>() <= tol;
}

}  // namespace isac::conic
