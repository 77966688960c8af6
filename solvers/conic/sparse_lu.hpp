#pragma once
// A square sparse LU factorization (SuiteSparse's KLU): the Newton systems of
// the refinement are unsymmetric, small and sparse, and keep one pattern over
// the steps of a solve, so the ordering is computed once per pattern.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/problem.hpp"

namespace isac::conic {

class SparseLu {
 public:
  SparseLu();
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  // Factors the compressed square matrix; the analysis is redone only when
  // the pattern differs from the last one. False when the matrix is
  // numerically singular (or KLU fails otherwise).
  bool factor(const SparseMatrix& matrix);
  // Solves in place with the last successful factorization.
  bool solve(Eigen::VectorXd& rhs);

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
  std::vector<int> outer_, inner_;
};

}  // namespace isac::conic
