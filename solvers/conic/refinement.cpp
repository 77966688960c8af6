#include "solvers/conic/refinement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace isac::conic {

namespace {

// Where a derivative weight is within this of 1 its row of -A dx + (I - P) dy
// is treated as a penalty (A dx nearly fixed there, see solve_newton);
// iterative refinement against the exact system removes what that costs.
constexpr double kPenalty = 1e-10;
// Relative diagonal shift keeping the reduced matrix definite where the
// point leaves a direction of x unconstrained (never at a regular solution).
constexpr double kShift = 1e-14;
constexpr int kRefinementSweeps = 3;
// Relative residual of the Newton system at which the sweeps stop: far below
// what a Newton step needs.
constexpr double kSolveTolerance = 1e-12;
// Reduced matrices with more entries than this are not formed: the Newton
// step would cost more than the splitting iterations it saves.
constexpr long kMaxReducedEntries = 1L << 22;

}  // namespace

ResidualMap::ResidualMap(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                         const ConeSpec& cone, int max_block_rows)
    : a_(a),
      b_(b),
      c_(c),
      cone_(cone),
      n_(static_cast<int>(a.cols())),
      m_(static_cast<int>(a.rows())) {
  int row = 0;
  for (; row < cone.zero + cone.nonneg; ++row) groups_.emplace_back(row, 1, -1);
  int block = 0;
  auto add_block = [&](int rows) {
    groups_.emplace_back(row, rows, block++);
    row += rows;
    if (rows > max_block_rows) assembles_ = false;
  };
  for (int q : cone.soc) add_block(q);
  for (int n : cone.psd) add_block(static_cast<int>(psd_rows(n)));
  for (int n : cone.hpsd) add_block(n * n);
  if (assembles_) build_pattern();
}

// The reduced matrix sum_g a_g' W_g a_g couples the x entries of each group;
// its pattern (both triangles and the diagonal) is fixed by A's.
void ResidualMap::build_pattern() {
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> rows_of_a = a_;
  long entries = n_;
  for (RowGroup& g : groups_) {
    for (int r = g.first; r < g.first + g.rows; ++r)
      for (decltype(rows_of_a)::InnerIterator it(rows_of_a, r); it; ++it)
        g.coupled.push_back(static_cast<int>(it.col()));
    std::sort(g.coupled.begin(), g.coupled.end());
    g.coupled.erase(std::unique(g.coupled.begin(), g.coupled.end()), g.coupled.end());
    entries += static_cast<long>(g.coupled.size()) * static_cast<long>(g.coupled.size());
    if (entries > kMaxReducedEntries) {
      assembles_ = false;
      return;
    }
  }
  std::vector<std::vector<int>> column_rows(n_);
  for (int j = 0; j < n_; ++j) column_rows[j].push_back(j);
  for (const RowGroup& g : groups_)
    for (int j : g.coupled)
      column_rows[j].insert(column_rows[j].end(), g.coupled.begin(), g.coupled.end());
  std::vector<int> col_ptr{0}, row_idx;
  for (auto& rows : column_rows) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    row_idx.insert(row_idx.end(), rows.begin(), rows.end());
    col_ptr.push_back(static_cast<int>(row_idx.size()));
  }
  for (RowGroup& g : groups_) {
    g.positions.clear();
    for (int j : g.coupled)
      for (int i : g.coupled) {
        const auto begin = row_idx.begin() + col_ptr[j], end = row_idx.begin() + col_ptr[j + 1];
        g.positions.push_back(static_cast<int>(std::lower_bound(begin, end, i) - row_idx.begin()));
      }
  }
  diagonal_.resize(n_);
  for (int j = 0; j < n_; ++j)
    diagonal_[j] = static_cast<int>(
        std::lower_bound(row_idx.begin() + col_ptr[j], row_idx.begin() + col_ptr[j + 1], j) -
        row_idx.begin());
  reduced_values_.assign(row_idx.size(), 0.0);
  symbolic_ = analyse_ldl(n_, std::move(col_ptr), std::move(row_idx));
  factor_ = std::make_unique<LdlFactor>(symbolic_);
  refresh();
}

void ResidualMap::refresh() {
  if (!assembles_) return;
  std::vector<int> row_group(m_);
  for (std::size_t k = 0; k < groups_.size(); ++k) {
    RowGroup& g = groups_[k];
    g.a.setZero(g.rows, static_cast<Eigen::Index>(g.coupled.size()));
    for (int r = g.first; r < g.first + g.rows; ++r) row_group[r] = static_cast<int>(k);
  }
  for (int j = 0; j < n_; ++j)
    for (SparseMatrix::InnerIterator it(a_, j); it; ++it) {
      RowGroup& g = groups_[row_group[it.row()]];
      const auto x = std::lower_bound(g.coupled.begin(), g.coupled.end(), j) - g.coupled.begin();
      g.a(it.row() - g.first, x) = it.value();
    }
  decomposed_ = false;
}

double ResidualMap::evaluate(const Eigen::VectorXd& z) {
  const int dim = n_ + m_;
  decomposed_ = false;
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

// Each group's derivative in its eigenbasis, and the reduced matrix
// sum_g a_eigen' diag(weight / max(1 - weight, kPenalty)) a_eigen, factored.
void ResidualMap::decompose_derivative() {
  decomposed_ = true;
  std::fill(reduced_values_.begin(), reduced_values_.end(), 0.0);
  Eigen::MatrixXd block;
  for (RowGroup& g : groups_) {
    if (g.block < 0)
      g.weight.setConstant(1, cone_derivative_.scalar_row(g.first));
    else
      cone_derivative_.block_weights(g.block, g.weight);
    g.a_eigen.resize(g.a.rows(), g.a.cols());
    change_basis(g, g.a, g.a_eigen, true);
    g.b_eigen.resize(g.rows);
    change_basis(g, b_.segment(g.first, g.rows), g.b_eigen, true);
    g.slack = (1.0 - g.weight.array()).max(kPenalty).matrix();
    g.gain = g.weight.cwiseQuotient(g.slack);
    block.noalias() = g.a_eigen.transpose() * g.gain.asDiagonal() * g.a_eigen;
    const double* value = block.data();
    for (int position : g.positions) reduced_values_[position] += *value++;
  }
  double largest = 0.0;
  for (int position : diagonal_) largest = std::max(largest, reduced_values_[position]);
  for (int position : diagonal_) reduced_values_[position] += kShift * (1.0 + largest);
  factored_ = factor_->factor(reduced_values_);
}

// Coordinates of y in the groups' eigenbases (t) throughout: there P is
// diagonal, and A' T = a_eigen', so no basis change is needed.
void ResidualMap::solve_reduced(const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_t,
                                Eigen::VectorXd& dx, Eigen::VectorXd& d_t) {
  dx = r_x;
  // One vector for every group's product: a temporary per group would cost
  // an allocation per group and solve.
  Eigen::VectorXd local;
  for (const RowGroup& g : groups_) {
    local.noalias() = g.a_eigen.transpose() * g.gain.cwiseProduct(r_t.segment(g.first, g.rows));
    for (std::size_t i = 0; i < g.coupled.size(); ++i) dx[g.coupled[i]] -= local[i];
  }
  factor_->solve(dx);
  d_t.resize(m_);
  for (const RowGroup& g : groups_) {
    gather(g, dx, local);
    auto part = d_t.segment(g.first, g.rows);
    part = r_t.segment(g.first, g.rows);
    part.noalias() += g.a_eigen * local;
    part.array() /= g.slack.array();
  }
}

void ResidualMap::gather(const RowGroup& g, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
  out.resize(static_cast<Eigen::Index>(g.coupled.size()));
  for (std::size_t i = 0; i < g.coupled.size(); ++i) out[i] = x[g.coupled[i]];
}

void ResidualMap::change_basis(const RowGroup& g, const Eigen::Ref<const Eigen::MatrixXd>& in,
                               Eigen::Ref<Eigen::MatrixXd> out, bool into) const {
  if (g.block < 0)
    out = in;
  else
    cone_derivative_.change_basis(g.block, in, out, into);
}

Eigen::VectorXd ResidualMap::derivative_times(const Eigen::Ref<const Eigen::VectorXd>& d) const {
  Eigen::VectorXd out(m_), local;
  for (const RowGroup& g : groups_) {
    local.resize(g.rows);
    change_basis(g, d.segment(g.first, g.rows), local, true);
    local.array() *= g.weight.array();
    change_basis(g, local, out.segment(g.first, g.rows), false);
  }
  return out;
}

// D N = ((Q - I) D Pi + I - N sign(w) e_tau') / |w|, and D Pi = diag(I, P, step)
// with P block diagonal; the tau column is e_tau.
Eigen::VectorXd ResidualMap::apply_newton(const Eigen::VectorXd& d) {
  if (!decomposed_) decompose_derivative();
  const int dim = n_ + m_;
  const auto dx = d.head(n_);
  const auto dy = d.segment(n_, m_);
  const Eigen::VectorXd p_dy = derivative_times(dy);
  const double inv_w = 1.0 / std::abs(w_);
  Eigen::VectorXd out(dim + 1);
  out.head(n_).noalias() = a_.transpose() * p_dy * inv_w;
  out.segment(n_, m_) = (dy - p_dy - a_ * dx) * inv_w;
  out[dim] = (-c_.dot(dx) - b_.dot(p_dy)) * inv_w + d[dim];
  return out;
}

// The x and y rows of the Newton system, times |w|, are
//   A' P dy = r_x,  -A dx + (I - P) dy = r_y.
// In a group's eigenbasis P is diagonal (weights p in [0, 1]), so the second
// row gives dy = (r_y + A dx) / (1 - p) entry by entry, and the first then
// reads sum_g A_g' diag(p / (1 - p)) A_g dx = r_x - sum_g A_g' diag(p / (1 - p)) r_y:
// the normal matrix of an interior-point method, of order n. Where p = 1
// (both eigenvalues positive, or K*'s free rows) A dx is fixed instead; the
// division by max(1 - p, kPenalty) makes that a penalty, and a few sweeps of
// iterative refinement against the exact rows remove its error.
bool ResidualMap::solve_newton(Eigen::VectorXd& rhs) {
  if (!decomposed_) decompose_derivative();
  if (!factored_) return false;
  const double abs_w = std::abs(w_);
  const Eigen::VectorXd r_x = abs_w * rhs.head(n_);
  Eigen::VectorXd r_t(m_);
  for (const RowGroup& g : groups_)
    change_basis(g, abs_w * rhs.segment(g.first + n_, g.rows), r_t.segment(g.first, g.rows), true);
  return solve_scaled(r_x, r_t, rhs[n_ + m_], rhs);
}

// |w| times the y rows of -N(z) are A x - tau b - (z - Pi(z)).
bool ResidualMap::newton_direction(Eigen::VectorXd& direction) {
  if (!decomposed_) decompose_derivative();
  if (!factored_) return false;
  const double abs_w = std::abs(w_);
  const double tau = projected_[n_ + m_];
  const Eigen::VectorXd r_x = -abs_w * value_.head(n_);
  Eigen::VectorXd r_t(m_), local, residual;
  for (const RowGroup& g : groups_) {
    auto part = r_t.segment(g.first, g.rows);
    if (g.block < 0 || !cone_derivative_.residual_coordinates(g.block, part)) {
      change_basis(g, -abs_w * value_.segment(g.first + n_, g.rows), part, true);
      continue;
    }
    residual = part;
    gather(g, projected_, local);
    part.noalias() = g.a_eigen * local;
    part -= tau * g.b_eigen + residual;
  }
  return solve_scaled(r_x, r_t, -value_[n_ + m_], direction);
}

// Swaps rather than copies: the trials' evaluate() overwrites whatever the
// current storage holds, and the blocks' sizes stay, so nothing allocates.
// The groups and the factor are only written by decompose_derivative, which
// the trials never reach, so they still belong to the kept point.
void ResidualMap::swap_kept() {
  std::swap(cone_derivative_, kept_.cone_derivative);
  projected_.swap(kept_.projected);
  value_.swap(kept_.value);
  std::swap(w_, kept_.w);
  std::swap(decomposed_, kept_.decomposed);
  std::swap(factored_, kept_.factored);
}

bool ResidualMap::solve_scaled(const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_t, double r_tau,
                               Eigen::VectorXd& out) {
  const int dim = n_ + m_;
  const double abs_w = std::abs(w_);
  Eigen::VectorXd dx, d_t, ddx, dd_t, local, push, e_x, e_t;
  solve_reduced(r_x, r_t, dx, d_t);
  const double r_norm = std::sqrt(r_x.squaredNorm() + r_t.squaredNorm());
  for (int sweep = 0; sweep < kRefinementSweeps; ++sweep) {
    e_x = r_x;
    e_t = r_t;
    for (const RowGroup& g : groups_) {
      const auto part = d_t.segment(g.first, g.rows);
      push.noalias() = g.a_eigen.transpose() * g.weight.cwiseProduct(part);
      for (std::size_t i = 0; i < g.coupled.size(); ++i) e_x[g.coupled[i]] -= push[i];
      gather(g, dx, local);
      auto residual = e_t.segment(g.first, g.rows);
      residual.noalias() += g.a_eigen * local;
      residual -= (1.0 - g.weight.array()).matrix().cwiseProduct(part);
    }
    if (std::sqrt(e_x.squaredNorm() + e_t.squaredNorm()) <= kSolveTolerance * r_norm) break;
    solve_reduced(e_x, e_t, ddx, dd_t);
    dx += ddx;
    d_t += dd_t;
  }
  out.resize(dim + 1);
  double b_p_dy = 0.0;
  for (const RowGroup& g : groups_) {
    const auto part = d_t.segment(g.first, g.rows);
    b_p_dy += g.b_eigen.dot(g.weight.cwiseProduct(part));
    change_basis(g, part, out.segment(n_ + g.first, g.rows), false);
  }
  out[dim] = r_tau - (-c_.dot(dx) - b_p_dy) / abs_w;
  out.head(n_) = dx;
  return out.allFinite();
}

RefinementStep refinement_step(ResidualMap& map, Eigen::VectorXd& z, double ceiling,
                               int backtracks) {
  RefinementStep step;
  step.norm_before = step.norm_after = map.value().norm();
  if (ceiling <= 0.0) ceiling = step.norm_before;
  if (!map.assembles() || !std::isfinite(step.norm_before) || step.norm_before == 0.0) return step;
  Eigen::VectorXd direction;
  if (!map.newton_direction(direction)) return step;
  direction[direction.size() - 1] = 0.0;
  map.swap_kept();
  double length = 1.0;
  for (int k = 0; k <= backtracks; ++k, length *= 0.5) {
    const Eigen::VectorXd trial = z + length * direction;
    const double norm = map.evaluate(trial);
    if (norm < ceiling) {
      z = trial;
      step.improved = true;
      step.norm_after = norm;
      return step;
    }
  }
  map.swap_kept();
  return step;
}

}  // namespace isac::conic
