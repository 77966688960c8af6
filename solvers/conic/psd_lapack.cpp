#include "solvers/conic/psd_lapack.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "solvers/conic/psd_vector.hpp"

extern "C" {
// LAPACK (Fortran calling convention, with gfortran's hidden string lengths).
void dsyevr_(const char* jobz, const char* range, const char* uplo, const int* n, double* a,
             const int* lda, const double* vl, const double* vu, const int* il, const int* iu,
             const double* abstol, int* m, double* w, double* z, const int* ldz, int* isuppz,
             double* work, const int* lwork, int* iwork, const int* liwork, int* info,
             std::size_t jobz_len, std::size_t range_len, std::size_t uplo_len);
}

namespace isac::conic {

LapackPsdProjector::LapackPsdProjector(int largest)
    : matrix_(largest, largest),
      lower_(largest, largest),
      vectors_(largest, largest),
      factor_(largest, largest),
      values_(largest),
      support_(2 * std::max(largest, 1)) {
  if (largest == 0) return;
  // Workspace query: the optimal sizes for the largest order also serve
  // every smaller one.
  const int n = largest;
  const double vl = 0.0, vu = 1.0, abstol = 0.0;
  const int il = 1, iu = n, lwork = -1, liwork = -1;
  int found = 0, info = 0, iwork_size = 0;
  double work_size = 0.0;
  dsyevr_("V", "V", "L", &n, lower_.data(), &n, &vl, &vu, &il, &iu, &abstol, &found, values_.data(),
          vectors_.data(), &n, support_.data(), &work_size, &lwork, &iwork_size, &liwork, &info, 1,
          1, 1);
  work_.resize(std::max<std::size_t>(static_cast<std::size_t>(work_size), 26 * n));
  iwork_.resize(std::max(iwork_size, 10 * n));
}

bool LapackPsdProjector::project(Eigen::Ref<Eigen::VectorXd> z, int n, int& positives) {
  auto m = matrix_.topLeftCorner(n, n);
  svec_to_matrix(z, n, m);
  auto a = lower_.topLeftCorner(n, n);
  a = m;
  // Every eigenvalue lies in [-|X|_F, |X|_F]; the interval (vl, vu] of one
  // sign then holds exactly the wanted ones.
  const double bound = m.norm() + 1.0;
  const bool want_positive = 2 * positives <= n;
  const double vl = want_positive ? 0.0 : -bound;
  const double vu = want_positive ? bound : 0.0;
  const double abstol = 0.0;
  const int il = 1, iu = n, lda = static_cast<int>(lower_.rows());
  const int ldz = static_cast<int>(vectors_.rows());
  const int lwork = static_cast<int>(work_.size()), liwork = static_cast<int>(iwork_.size());
  int found = 0, info = 0;
  dsyevr_("V", "V", "L", &n, a.data(), &lda, &vl, &vu, &il, &iu, &abstol, &found, values_.data(),
          vectors_.data(), &ldz, support_.data(), work_.data(), &lwork, iwork_.data(), &liwork,
          &info, 1, 1, 1);
  if (info != 0) return false;
  positives = want_positive ? found : n - found;
  if (positives == n) return true;  // already PSD
  auto out = factor_.topLeftCorner(n, n);
  if (positives == 0) {
    z.setZero();
    return true;
  }
  // X+ = sum over positive lambda of lambda v v', or X + sum over negative
  // lambda of |lambda| v v': one symmetric rank-k update either way.
  const Eigen::MatrixXd scaled =
      vectors_.topLeftCorner(n, found) * values_.head(found).cwiseAbs().cwiseSqrt().asDiagonal();
  if (want_positive)
    out.triangularView<Eigen::Lower>().setZero();
  else
    out.triangularView<Eigen::Lower>() = m;
  out.selfadjointView<Eigen::Lower>().rankUpdate(scaled, 1.0);
  matrix_to_svec(out, n, z);
  return true;
}

}  // namespace isac::conic
