#pragma once
// The cone K of min c'x s.t. Ax + s = b, s in K, as a product of a zero cone,
// a nonnegative orthant, second-order cones, real symmetric PSD cones and
// complex Hermitian PSD cones, in that row order. A PSD block of order n
// occupies n(n+1)/2 rows holding the lower triangle column by column,
// off-diagonal entries scaled by sqrt(2) so that the Euclidean inner product
// of two such vectors equals the trace inner product. A Hermitian block of
// order n occupies n^2 rows: column by column, the real diagonal entry, then
// sqrt(2) Re and sqrt(2) Im of each entry below it (inner product Re tr(XY)).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "solvers/conic/psd_lapack.hpp"

namespace isac::conic {

struct ConeSpec {
  int zero = 0;           // rows fixed to s = 0 (equalities)
  int nonneg = 0;         // rows with s >= 0
  std::vector<int> soc;   // each entry q: rows (t, x) with ||x|| <= t, q = 1 + dim x
  std::vector<int> psd;   // each entry n: an n x n symmetric PSD block
  std::vector<int> hpsd;  // each entry n: an n x n complex Hermitian PSD block

  // Number of rows the cone occupies; throws std::invalid_argument when it
  // exceeds the solver's int row index.
  int dim() const;
  // Throws std::invalid_argument naming the bad field if a size is not
  // positive, or if the rows exceed the int row index.
  void validate() const;
};

// Rows of a PSD block of order n, in 64 bits: n(n+1) overflows int from
// n = 46341 on. A validated cone's blocks fit in int (ConeSpec::dim).
constexpr std::int64_t psd_rows(std::int64_t n) {
  return n * (n + 1) / 2;
}

// Scratch space for the PSD projections, sized once for the largest block.
class ConeWorkspace {
 public:
  explicit ConeWorkspace(const ConeSpec& cone);
  Eigen::MatrixXd& matrix() { return matrix_; }
  Eigen::MatrixXd& scratch() { return scratch_; }
  Eigen::MatrixXd& factor() { return factor_; }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eigen_solver() { return eigen_; }
  Eigen::VectorXd& values() { return values_; }
  LapackPsdProjector& lapack() { return lapack_; }
  // Positive-eigenvalue count of PSD block `block` at its last projection
  // (the side LAPACK computes); the slot past the last block serves
  // project_psd calls made outside a cone.
  int& positives_hint(int block) { return hints_[std::min<std::size_t>(block, hints_.size() - 1)]; }

 private:
  Eigen::MatrixXd matrix_;
  Eigen::MatrixXd scratch_;
  Eigen::MatrixXd factor_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
  Eigen::VectorXd values_;
  LapackPsdProjector lapack_;
  std::vector<int> hints_;
};

// Euclidean projection of z onto the dual cone K* (in place). K* equals K
// except for the zero cone, whose dual is the whole space.
void project_dual_cone(const ConeSpec& cone, Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work);

// Euclidean projection of z onto K itself (in place); used by tests and by the
// infeasibility certificates.
void project_cone(const ConeSpec& cone, Eigen::Ref<Eigen::VectorXd> z, ConeWorkspace& work);

// Single-cone projections, exposed for testing against brute force.
void project_soc(Eigen::Ref<Eigen::VectorXd> z);
void project_psd(Eigen::Ref<Eigen::VectorXd> z, int n, ConeWorkspace& work);
// Blocks of at least this order go to LAPACK's partial eigen solver (and
// should it fail, to the workspace's dynamic-size Eigen solver); smaller ones
// above order 2 to an Eigen solver on stack matrices of at most this size.
inline constexpr int kLapackMinOrder = 20;
using SmallSymmetricMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                           kLapackMinOrder - 1, kLapackMinOrder - 1>;
void project_hpsd(Eigen::Ref<Eigen::VectorXd> z, int n);

// Distance-free membership test with tolerance, used by certificate checks.
bool in_cone(const ConeSpec& cone, const Eigen::Ref<const Eigen::VectorXd>& s, double tol);

}  // namespace isac::conic
