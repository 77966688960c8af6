#pragma once
// Problem data of min c'x s.t. Ax + s = b, s in K; its dual is
// max -b'y s.t. A'y + c = 0, y in K*.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "solvers/conic/cones.hpp"

namespace isac::conic {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct ConicProblem {
  SparseMatrix a;  // m x n, compressed
  Eigen::VectorXd b;
  Eigen::VectorXd c;
  ConeSpec cone;

  int variables() const { return static_cast<int>(a.cols()); }
  int constraints() const { return static_cast<int>(a.rows()); }
  // Throws std::invalid_argument naming the inconsistent field (sizes, NaN).
  void validate() const;
};

// A primal-dual point: x (n), y (m, dual), s (m, slack).
struct ConicSolution {
  Eigen::VectorXd x;
  Eigen::VectorXd y;
  Eigen::VectorXd s;
};

}  // namespace isac::conic
