#pragma once
// Sparse LDL' factorization of a symmetric quasi-definite matrix through
// SuiteSparse LDL with an AMD fill-reducing ordering. The symbolic analysis
// (ordering, elimination tree, column counts) depends only on the pattern and
// is shared, read-only, by every factor with that pattern.
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace isac::conic {

struct LdlSymbolic {
  int n = 0;
  std::vector<int> col_ptr;  // the full symmetric pattern, CSC
  std::vector<int> row_idx;
  std::vector<int> perm;
  std::vector<int> inv_perm;
  std::vector<int> l_col_ptr;
  std::vector<int> parent;
  std::vector<int> l_nnz;

  int factor_nonzeros() const { return l_col_ptr.empty() ? 0 : l_col_ptr.back(); }
};

// Orders (AMD) and analyses a full symmetric pattern (both triangles, with the
// diagonal). Throws std::runtime_error if AMD rejects the pattern.
std::shared_ptr<const LdlSymbolic> analyse_ldl(int n, std::vector<int> col_ptr,
                                               std::vector<int> row_idx);

class LdlFactor {
 public:
  explicit LdlFactor(std::shared_ptr<const LdlSymbolic> symbolic);

  // Numeric factorization of the matrix with the analysed pattern and these
  // values (in pattern order). False if a pivot is zero.
  bool factor(const std::vector<double>& values);
  // Solves in place with the last factorization.
  void solve(Eigen::Ref<Eigen::VectorXd> rhs);

  const std::shared_ptr<const LdlSymbolic>& symbolic() const { return symbolic_; }

 private:
  std::shared_ptr<const LdlSymbolic> symbolic_;
  std::vector<int> l_nnz_;  // LDL rewrites these counts during a factorization
  std::vector<int> l_row_idx_;
  std::vector<double> l_values_;
  std::vector<double> diag_;
  std::vector<double> work_;
  std::vector<int> pattern_work_;
  std::vector<int> flag_work_;
};

}  // namespace isac::conic
