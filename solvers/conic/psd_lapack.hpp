#pragma once
// Projection of a large symmetric block onto the PSD cone with LAPACK's
// dsyevr (MRRR), computing only the eigenpairs of one sign: the positive ones
// when they were the minority at the last projection of this block, else the
// negative ones (X+ = X - X-). For the large, low-rank blocks of SDPLIB this
// skips most of the eigenvector work that a full decomposition does.
#include <vector>

#include <Eigen/Core>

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
  Eigen::MatrixXd matrix_, lower_, vectors_, factor_;
  Eigen::VectorXd values_;
  std::vector<double> work_;
  std::vector<int> iwork_, support_;
};

}  // namespace isac::conic
