#include "solvers/conic/psd_lapack.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "solvers/conic/psd_vector.hpp"

extern "C" {
// LAPACK's MRRR eigen solver of a symmetric tridiagonal matrix (Fortran
// calling convention, with gfortran's hidden string lengths).
void dstemr_(const char* jobz, const char* range, const int* n, double* d, double* e,
             const double* vl, const double* vu, const int* il, const int* iu, int* m, double* w,
             double* z, const int* ldz, const int* nzc, int* isuppz, int* tryrac, double* work,
             const int* lwork, int* iwork, const int* liwork, int* info, std::size_t jobz_len,
             std::size_t range_len);
}

namespace isac::conic {

LapackPsdProjector::LapackPsdProjector(int largest)
    : matrix_(largest, largest),
      vectors_(largest, largest),
      factor_(largest, largest),
      diagonal_(largest),
      off_diagonal_(largest),
      values_(largest),
      work_(18 * std::max(largest, 1)),
      iwork_(10 * std::max(largest, 1)),
      support_(2 * std::max(largest, 1)) {}

bool LapackPsdProjector::project(Eigen::Ref<Eigen::VectorXd> z, int n, int& positives) {
  auto m = matrix_.topLeftCorner(n, n);
  svec_to_matrix(z, n, m);
  // m = Q T Q': Eigen's blocked Householder tridiagonalization, which is
  // faster than LAPACK's dsytrd on the reference BLAS Debian installs.
  tridiagonal_.compute(m);
  diagonal_.head(n) = tridiagonal_.diagonal();
  off_diagonal_.head(n - 1) = tridiagonal_.subDiagonal();
  // Every eigenvalue lies in [-|X|_F, |X|_F]; the interval (vl, vu] of one
  // sign then holds exactly the wanted ones. One sign only, because MRRR is
  // slow on the clustered spectra of the other side (docs/experiments-log.md,
  // "Conic solver: tried and not kept").
  const double bound = m.norm() + 1.0;
  const bool want_positive = 2 * positives <= n;
  const double vl = want_positive ? 0.0 : -bound;
  const double vu = want_positive ? bound : 0.0;
  const int il = 1, iu = n, ldz = static_cast<int>(vectors_.rows()), nzc = n;
  const int lwork = static_cast<int>(work_.size()), liwork = static_cast<int>(iwork_.size());
  int found = 0, info = 0, tryrac = 0;
  dstemr_("V", "V", &n, diagonal_.data(), off_diagonal_.data(), &vl, &vu, &il, &iu, &found,
          values_.data(), vectors_.data(), &ldz, &nzc, support_.data(), &tryrac, work_.data(),
          &lwork, iwork_.data(), &liwork, &info, 1, 1);
  if (info != 0) return false;
  positives = want_positive ? found : n - found;
  if (positives == n) return true;  // already PSD
  if (positives == 0) {
    z.setZero();
    return true;
  }
  const int first = 0;
  // Eigenvectors of m = Q times those of T, then X+ = sum over positive
  // lambda of lambda v v', or X + sum over negative lambda of |lambda| v v':
  // one symmetric rank-k update either way.
  auto v = vectors_.block(0, first, n, found);
  v.applyOnTheLeft(tridiagonal_.matrixQ());
  v *= values_.segment(first, found).cwiseAbs().cwiseSqrt().asDiagonal();
  auto out = factor_.topLeftCorner(n, n);
  if (want_positive)
    out.triangularView<Eigen::Lower>().setZero();
  else
    out.triangularView<Eigen::Lower>() = m;
  out.selfadjointView<Eigen::Lower>().rankUpdate(v, 1.0);
  matrix_to_svec(out, n, z);
  return true;
}

}  // namespace isac::conic
