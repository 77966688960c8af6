#pragma once
// The quasi-definite system of each iteration,
//   [rho_x I   A'     ] [x]   [r_x]
//   [A       -diag(dy)] [y] = [r_y],
// assembled once, refactored numerically when rho_x, dy or A's values change.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/ldl_factor.hpp"
#include "solvers/conic/problem.hpp"

namespace isac::conic {

class KktSystem {
 public:
  // Builds the pattern of A (m x n) and analyses it unless a symbolic
  // analysis of the same pattern is given (std::invalid_argument otherwise).
  explicit KktSystem(const SparseMatrix& a, std::shared_ptr<const LdlSymbolic> symbolic = nullptr);

  // New values of A with the pattern given at construction.
  void set_matrix_values(const SparseMatrix& a);
  // Numeric factorization with these diagonal weights; throws
  // std::runtime_error on a zero pivot.
  void factor(double rho_x, const Eigen::VectorXd& dy);
  // Solves, in place, Q z = r with Q = [rho_x I, A'; -A, diag(dy)] (the
  // nonsymmetric form the splitting needs).
  void solve_q(Eigen::Ref<Eigen::VectorXd> r);

  const std::shared_ptr<const LdlSymbolic>& symbolic() const { return factor_.symbolic(); }

 private:
  int n_ = 0;
  int m_ = 0;
  std::vector<double> values_;
  std::vector<int> diag_pos_;   // value index of each diagonal entry
  std::vector<int> lower_pos_;  // value index of A's k-th nonzero, (n + i, j)
  std::vector<int> upper_pos_;  // value index of its transpose, (j, n + i)
  LdlFactor factor_;

  static std::shared_ptr<const LdlSymbolic> build(const SparseMatrix& a,
                                                  std::shared_ptr<const LdlSymbolic> given,
                                                  std::vector<int>& diag_pos,
                                                  std::vector<int>& lower_pos,
                                                  std::vector<int>& upper_pos);
};

}  // namespace isac::conic
