#include "solvers/conic/schur_complement.hpp"

#include <map>
#include <utility>
#include <vector>

namespace isac::conic {

namespace {

// Both triangles of a symmetric F, so that products need no case split.
struct Expanded {
  std::vector<int> row, col;
  std::vector<double> value;
};

Expanded expand(const BlockEntries& f) {
  Expanded out;
  for (int k = 0; k < f.size(); ++k) {
    out.row.push_back(f.row[k]);
    out.col.push_back(f.col[k]);
    out.value.push_back(f.value[k]);
    if (f.row[k] != f.col[k]) {
      out.row.push_back(f.col[k]);
      out.col.push_back(f.row[k]);
      out.value.push_back(f.value[k]);
    }
  }
  return out;
}

// tr(F_i G) = sum_pq F_i(p, q) G(q, p).
double trace_product(const Expanded& f, const Eigen::MatrixXd& g) {
  double sum = 0.0;
  for (std::size_t k = 0; k < f.value.size(); ++k) sum += f.value[k] * g(f.col[k], f.row[k]);
  return sum;
}

void add_psd_block(const OperatorBlock& block, const Eigen::MatrixXd& x,
                   const Eigen::MatrixXd& z_inverse, Eigen::MatrixXd& m) {
  const int n = block.order;
  std::vector<Expanded> f;
  f.reserve(block.matrices.size());
  for (const BlockEntries& entries : block.matrices) f.push_back(expand(entries));
  double earlier_entries = 0.0;  // entries of the F_i before F_j, and F_j
  for (std::size_t a = 0; a < f.size(); ++a) {
    const Expanded& fj = f[a];
    const int j = block.constraints[a];
    earlier_entries += static_cast<double>(fj.value.size());
    std::map<int, int> rows;  // the rows F_j touches, numbered
    for (int r : fj.row) rows.emplace(r, 0);
    int next = 0;
    for (auto& [r, k] : rows) k = next++;
    const double dense_cost = static_cast<double>(n) * n * next + earlier_entries;
    const double sparse_cost = static_cast<double>(fj.value.size()) * earlier_entries;
    if (sparse_cost <= dense_cost) {
      // sum over (p, q) of F_i and (s, t) of F_j: F_i(p, q) X(q, s) F_j(s, t) Z^-1(t, p).
      for (std::size_t b = 0; b <= a; ++b) {
        const Expanded& fi = f[b];
        double sum = 0.0;
        for (std::size_t k = 0; k < fi.value.size(); ++k) {
          const int p = fi.row[k], q = fi.col[k];
          double inner_sum = 0.0;
          for (std::size_t l = 0; l < fj.value.size(); ++l)
            inner_sum += fj.value[l] * x(q, fj.row[l]) * z_inverse(fj.col[l], p);
          sum += fi.value[k] * inner_sum;
        }
        m(block.constraints[b], j) += sum;
      }
      continue;
    }
    // G = X F_j Z^-1 = X(:, R) (F_j Z^-1)(R, :), R the rows F_j touches.
    Eigen::MatrixXd fz = Eigen::MatrixXd::Zero(next, n);
    Eigen::MatrixXd xr(n, next);
    for (const auto& [r, k] : rows) xr.col(k) = x.col(r);
    for (std::size_t l = 0; l < fj.value.size(); ++l)
      fz.row(rows.at(fj.row[l])) += fj.value[l] * z_inverse.row(fj.col[l]);
    const Eigen::MatrixXd g = xr * fz;
    for (std::size_t b = 0; b <= a; ++b) m(block.constraints[b], j) += trace_product(f[b], g);
  }
}

// A diagonal block: M_ij += sum_k F_i(k) F_j(k) x_k / z_k.
void add_diagonal_block(const OperatorBlock& block, const Eigen::MatrixXd& x,
                        const Eigen::MatrixXd& z_inverse, Eigen::MatrixXd& m) {
  std::vector<std::vector<std::pair<int, double>>> at(block.order);
  for (std::size_t a = 0; a < block.matrices.size(); ++a) {
    const BlockEntries& f = block.matrices[a];
    for (int k = 0; k < f.size(); ++k) at[f.row[k]].emplace_back(block.constraints[a], f.value[k]);
  }
  for (int k = 0; k < block.order; ++k) {
    const double w = x(k, 0) * z_inverse(k, 0);
    for (const auto& [i, vi] : at[k])
      for (const auto& [j, vj] : at[k])
        if (i <= j) m(i, j) += w * vi * vj;
  }
}

}  // namespace

Eigen::MatrixXd schur_complement(const SdpaOperator& op, const BlockMatrices& x,
                                 const BlockMatrices& z_inverse) {
  const int m = op.constraints();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t b = 0; b < op.blocks().size(); ++b) {
    const OperatorBlock& block = op.blocks()[b];
    if (block.diagonal)
      add_diagonal_block(block, x[b], z_inverse[b], out);
    else
      add_psd_block(block, x[b], z_inverse[b], out);
  }
  // Only i <= j was formed.
  out.triangularView<Eigen::StrictlyLower>() =
      out.transpose().triangularView<Eigen::StrictlyLower>();
  return out;
}

}  // namespace isac::conic
