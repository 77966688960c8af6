#pragma once
// Projection of a large symmetric block onto the PSD cone: Eigen's
// tridiagonalization, then LAPACK's MRRR (dstemr) for only the eigenpairs of
// one sign, mapped back by the Householder reflectors: the positive ones
// when they were the minority at the last projection of this block, else the
// negative ones (X+ = X - X-). For the large, low-rank blocks of SDPLIB this
// skips most of the eigenvector work that a full decomposition does.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace isac::conic {

class LapackPsdProjector {
 public:
  // Sizes the workspace for blocks of order up to `largest`.
  explicit LapackPsdProjector(int largest = 0);

  // Projects the packed block z (order n) in place; `positives` is the count
  // of positive eigenvalues seen last time (the choice of side; any value is
  // correct) and receives the new count. Returns false if LAPACK failed, with
  // z untouched.
  bool project(Eigen::Ref<Eigen::VectorXd> z, int n, int& positives);

 private:
  Eigen::MatrixXd matrix_, vectors_, factor_;
  Eigen::Tridiagonalization<Eigen::MatrixXd> tridiagonal_;
  Eigen::VectorXd diagonal_, off_diagonal_, values_;
  std::vector<double> work_;
  std::vector<int> iwork_, support_;
};

}  // namespace isac::conic
