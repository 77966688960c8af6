#include "solvers/conic/refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isac::conic {

ResidualMap::ResidualMap(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                         const ConeSpec& cone, int max_block_rows)
    : a_(a),
      b_(b),
      c_(c),
      cone_(cone),
      n_(static_cast<int>(a.cols())),
      m_(static_cast<int>(a.rows())) {
  int row = 0;
  for (; row < cone.zero + cone.nonneg; ++row) groups_.push_back({row, 1, -1, {}, {}, {}});
  int block = 0;
  auto add_block = [&](int rows) {
    groups_.push_back({row, rows, block++, {}, {}, {}});
    row += rows;
    if (rows > max_block_rows) assembles_ = false;
  };
  for (int q : cone.soc) add_block(q);
  for (int n : cone.psd) add_block(psd_rows(n));
  for (int n : cone.hpsd) add_block(n * n);
  if (assembles_) build_pattern();
}

void ResidualMap::build_pattern() {
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> rows_of_a = a_;
  row_group_.resize(m_);
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    RowGroup& g = groups_[k];
    for (int r = g.first; r < g.first + g.rows; ++r) {
      row_group_[r] = static_cast<int>(k);
      for (decltype(rows_of_a)::InnerIterator it(rows_of_a, r); it; ++it)
        g.coupled.push_back(static_cast<int>(it.col()));
    }
    std::sort(g.coupled.begin(), g.coupled.end());
    g.coupled.erase(std::unique(g.coupled.begin(), g.coupled.end()), g.coupled.end());
  }
  // Columns: x (the rows of -A and -c of Q), then each y group (its coupled
  // x rows, its own rows, tau), then e_tau; values are set per point. Rows
  // come sorted within each column, so the pattern is written directly.
  const int dim = n_ + m_;
  std::vector<int> outer{0}, inner;
  for (int j = 0; j < n_; ++j) {
    for (SparseMatrix::InnerIterator it(a_, j); it; ++it)
      inner.push_back(n_ + static_cast<int>(it.row()));
    inner.push_back(dim);
    outer.push_back(static_cast<int>(inner.size()));
  }
  for (const RowGroup& g : groups_)
    for (int jj = 0; jj < g.rows; ++jj) {
      inner.insert(inner.end(), g.coupled.begin(), g.coupled.end());
      for (int r = 0; r < g.rows; ++r) inner.push_back(n_ + g.first + r);
      inner.push_back(dim);
      outer.push_back(static_cast<int>(inner.size()));
    }
  inner.push_back(dim);
  outer.push_back(static_cast<int>(inner.size()));
  newton_.resize(dim + 1, dim + 1);
  newton_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), newton_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), newton_.innerIndexPtr());
  std::fill_n(newton_.valuePtr(), inner.size(), 0.0);
  refresh();
}

void ResidualMap::refresh() {
  if (!assembles_) return;
  for (RowGroup& g : groups_) {
    g.a.setZero(g.rows, static_cast<Eigen::Index>(g.coupled.size()));
    g.b = b_.segment(g.first, g.rows);
  }
  for (int j = 0; j < n_; ++j)
    for (SparseMatrix::InnerIterator it(a_, j); it; ++it) {
      RowGroup& g = groups_[row_group_[it.row()]];
      const auto x = std::lower_bound(g.coupled.begin(), g.coupled.end(), j) - g.coupled.begin();
      g.a(it.row() - g.first, x) = it.value();
    }
}

double ResidualMap::evaluate(const Eigen::VectorXd& z) {
  const int dim = n_ + m_;
  projected_.resize(dim + 1);
  projected_.head(n_) = z.head(n_);
  cone_derivative_.evaluate(cone_, z.segment(n_, m_), projected_.segment(n_, m_));
  w_ = z[dim];
  projected_[dim] = std::max(w_, 0.0);
  // value = Q u - u + z
  const auto x = projected_.head(n_);
  const auto y = projected_.segment(n_, m_);
  const double tau = projected_[dim];
  value_.resize(dim + 1);
  value_.head(n_).noalias() = a_.transpose() * y;
  value_.head(n_) += tau * c_;
  value_.segment(n_, m_).noalias() = -(a_ * x);
  value_.segment(n_, m_) += tau * b_;
  value_[dim] = -c_.dot(x) - b_.dot(y);
  value_ += z - projected_;
  if (w_ == 0.0) return std::numeric_limits<double>::infinity();
  value_ /= std::abs(w_);
  return value_.norm();
}

// D N = ((Q - I) D Pi + I - N sign(w) e_tau') / |w|, and D Pi = diag(I, P, step)
// with P block diagonal. Outside the tau column: x column j is Q's column
// (-A e_j, -c_j); a y column of group g holds A_g' P_g on the coupled x rows,
// I - P_g on the group's rows, and -b_g' P_g on the tau row.
const SparseMatrix& ResidualMap::newton_matrix() {
  const double inv_w = 1.0 / std::abs(w_);
  double* value = newton_.valuePtr();
  for (int j = 0; j < n_; ++j) {
    for (SparseMatrix::InnerIterator it(a_, j); it; ++it) *value++ = -it.value() * inv_w;
    *value++ = -c_[j] * inv_w;
  }
  Eigen::MatrixXd p, coupled;
  Eigen::RowVectorXd tau_row;
  for (const RowGroup& g : groups_) {
    if (g.block < 0) {
      p.setConstant(1, 1, cone_derivative_.scalar_row(g.first));
    } else {
      cone_derivative_.dense_block(g.block, p);
    }
    coupled.noalias() = g.a.transpose() * p;
    tau_row.noalias() = -(g.b.transpose() * p);
    for (int jj = 0; jj < g.rows; ++jj) {
      for (Eigen::Index x = 0; x < coupled.rows(); ++x) *value++ = coupled(x, jj) * inv_w;
      for (int r = 0; r < g.rows; ++r) *value++ = ((r == jj ? 1.0 : 0.0) - p(r, jj)) * inv_w;
      *value++ = tau_row[jj] * inv_w;
    }
  }
  *value = 1.0;
  return newton_;
}

RefinementStep refinement_step(ResidualMap& map, Eigen::VectorXd& z, SparseLu& lu, int backtracks) {
  RefinementStep step;
  step.norm_before = step.norm_after = map.value().norm();
  if (!map.assembles() || !std::isfinite(step.norm_before) || step.norm_before == 0.0) return step;
  Eigen::VectorXd direction = -map.value();
  if (!lu.factor(map.newton_matrix()) || !lu.solve(direction)) return step;
  direction[direction.size() - 1] = 0.0;
  double length = 1.0;
  for (int k = 0; k <= backtracks; ++k, length *= 0.5) {
    const Eigen::VectorXd trial = z + length * direction;
    const double norm = map.evaluate(trial);
    if (norm < step.norm_before) {
      z = trial;
      step.improved = true;
      step.norm_after = norm;
      return step;
    }
  }
  map.evaluate(z);
  return step;
}

}  // namespace isac::conic
