#include "solvers/conic/ldl_factor.hpp"

#include <stdexcept>

extern "C" {
#include <amd.h>
#include <ldl.h>
}

namespace isac::conic {

std::shared_ptr<const LdlSymbolic> analyse_ldl(int n, std::vector<int> col_ptr,
                                               std::vector<int> row_idx) {
  auto s = std::make_shared<LdlSymbolic>();
  s->n = n;
  s->col_ptr = std::move(col_ptr);
  s->row_idx = std::move(row_idx);
  s->perm.resize(n);
  s->inv_perm.resize(n);
  s->l_col_ptr.resize(n + 1);
  s->parent.resize(n);
  s->l_nnz.resize(n);
  double control[AMD_CONTROL];
  double info[AMD_INFO];
  amd_defaults(control);
  const int status =
      amd_order(n, s->col_ptr.data(), s->row_idx.data(), s->perm.data(), control, info);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED)
    throw std::runtime_error("AMD ordering failed with status " + std::to_string(status));
  std::vector<int> flag(n);
  ldl_symbolic(n, s->col_ptr.data(), s->row_idx.data(), s->l_col_ptr.data(), s->parent.data(),
               s->l_nnz.data(), flag.data(), s->perm.data(), s->inv_perm.data());
  return s;
}

LdlFactor::LdlFactor(std::shared_ptr<const LdlSymbolic> symbolic)
    : symbolic_(std::move(symbolic)),
      l_nnz_(symbolic_->l_nnz),
      l_row_idx_(symbolic_->factor_nonzeros()),
      l_values_(symbolic_->factor_nonzeros()),
      diag_(symbolic_->n),
      work_(symbolic_->n),
      pattern_work_(symbolic_->n),
      flag_work_(symbolic_->n) {}

bool LdlFactor::factor(const std::vector<double>& values) {
  // LDL's C interface takes non-const pointers but only reads the pattern,
  // ordering and elimination tree.
  LdlSymbolic& s = const_cast<LdlSymbolic&>(*symbolic_);
  const int done =
      ldl_numeric(s.n, s.col_ptr.data(), s.row_idx.data(), const_cast<double*>(values.data()),
                  s.l_col_ptr.data(), s.parent.data(), l_nnz_.data(), l_row_idx_.data(),
                  l_values_.data(), diag_.data(), work_.data(), pattern_work_.data(),
                  flag_work_.data(), s.perm.data(), s.inv_perm.data());
  return done == s.n;
}

void LdlFactor::solve(Eigen::Ref<Eigen::VectorXd> rhs) {
  LdlSymbolic& s = const_cast<LdlSymbolic&>(*symbolic_);
  const int n = s.n;
  ldl_perm(n, work_.data(), rhs.data(), s.perm.data());
  ldl_lsolve(n, work_.data(), s.l_col_ptr.data(), l_row_idx_.data(), l_values_.data());
  ldl_dsolve(n, work_.data(), diag_.data());
  ldl_ltsolve(n, work_.data(), s.l_col_ptr.data(), l_row_idx_.data(), l_values_.data());
  ldl_permt(n, rhs.data(), work_.data(), s.perm.data());
}

}  // namespace isac::conic
