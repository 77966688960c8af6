#include "solvers/conic/kkt_system.hpp"

#include <stdexcept>
#include <string>

namespace isac::conic {

std::shared_ptr<const LdlSymbolic> KktSystem::build(const SparseMatrix& a,
                                                    std::shared_ptr<const LdlSymbolic> given,
                                                    std::vector<int>& diag_pos,
                                                    std::vector<int>& lower_pos,
                                                    std::vector<int>& upper_pos) {
  const int n = static_cast<int>(a.cols());
  const int m = static_cast<int>(a.rows());
  const int dim = n + m;
  // Row lists of A' (the columns n..n+m-1 of the upper block), with the index
  // of each entry in A's value array.
  std::vector<int> row_count(m + 1, 0);
  for (int k = 0; k < a.nonZeros(); ++k) ++row_count[a.innerIndexPtr()[k] + 1];
  for (int i = 0; i < m; ++i) row_count[i + 1] += row_count[i];
  std::vector<int> row_cols(a.nonZeros());
  std::vector<int> row_src(a.nonZeros());
  {
    std::vector<int> next(row_count.begin(), row_count.end() - 1);
    for (int j = 0; j < n; ++j)
      for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
        const int slot = next[a.innerIndexPtr()[k]]++;
        row_cols[slot] = j;
        row_src[slot] = k;
      }
  }
  std::vector<int> col_ptr(dim + 1, 0);
  std::vector<int> row_idx;
  row_idx.reserve(dim + 2 * a.nonZeros());
  diag_pos.assign(dim, 0);
  lower_pos.assign(a.nonZeros(), 0);
  upper_pos.assign(a.nonZeros(), 0);
  for (int j = 0; j < n; ++j) {
    diag_pos[j] = static_cast<int>(row_idx.size());
    row_idx.push_back(j);
    for (int k = a.outerIndexPtr()[j]; k < a.outerIndexPtr()[j + 1]; ++k) {
      lower_pos[k] = static_cast<int>(row_idx.size());
      row_idx.push_back(n + a.innerIndexPtr()[k]);
    }
    col_ptr[j + 1] = static_cast<int>(row_idx.size());
  }
  for (int i = 0; i < m; ++i) {
    for (int slot = row_count[i]; slot < row_count[i + 1]; ++slot) {
      upper_pos[row_src[slot]] = static_cast<int>(row_idx.size());
      row_idx.push_back(row_cols[slot]);
    }
    diag_pos[n + i] = static_cast<int>(row_idx.size());
    row_idx.push_back(n + i);
    col_ptr[n + i + 1] = static_cast<int>(row_idx.size());
  }
  if (given) {
    if (given->n != dim || given->col_ptr != col_ptr || given->row_idx != row_idx)
      throw std::invalid_argument(
          "shared symbolic analysis does not match the pattern of problem.a");
    return given;
  }
  return analyse_ldl(dim, std::move(col_ptr), std::move(row_idx));
}

KktSystem::KktSystem(const SparseMatrix& a, std::shared_ptr<const LdlSymbolic> symbolic)
    : n_(static_cast<int>(a.cols())),
      m_(static_cast<int>(a.rows())),
      factor_(build(a, std::move(symbolic), diag_pos_, lower_pos_, upper_pos_)) {
  values_.assign(factor_.symbolic()->row_idx.size(), 0.0);
  set_matrix_values(a);
}

void KktSystem::set_matrix_values(const SparseMatrix& a) {
  if (a.nonZeros() != static_cast<Eigen::Index>(lower_pos_.size()) || a.cols() != n_ ||
      a.rows() != m_)
    throw std::invalid_argument("problem.a changed its pattern: " + std::to_string(a.nonZeros()) +
                                " nonzeros, expected " + std::to_string(lower_pos_.size()));
  for (int k = 0; k < a.nonZeros(); ++k) {
    values_[lower_pos_[k]] = a.valuePtr()[k];
    values_[upper_pos_[k]] = a.valuePtr()[k];
  }
}

void KktSystem::factor(double rho_x, const Eigen::VectorXd& dy) {
  for (int j = 0; j < n_; ++j) values_[diag_pos_[j]] = rho_x;
  for (int i = 0; i < m_; ++i) values_[diag_pos_[n_ + i]] = -dy[i];
  if (!factor_.factor(values_))
    throw std::runtime_error("LDL factorization of the KKT system hit a zero pivot");
}

void KktSystem::solve_q(Eigen::Ref<Eigen::VectorXd> r) {
  r.tail(m_) = -r.tail(m_);
  factor_.solve(r);
}

}  // namespace isac::conic
