#include "solvers/conic/sdpa_operator.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace isac::conic {

namespace {

void add_entry(BlockEntries& to, const SdpaEntry& e) {
  to.row.push_back(e.row);
  to.col.push_back(e.col);
  to.value.push_back(e.value);
}

// tr(F S) for one block's entries; an off-diagonal entry stands for both
// (r, c) and (c, r) of the symmetric F.
double trace_with(const BlockEntries& f, const Eigen::MatrixXd& s, bool diagonal) {
  double sum = 0.0;
  for (int k = 0; k < f.size(); ++k) {
    const int r = f.row[k], c = f.col[k];
    if (diagonal)
      sum += f.value[k] * s(r, 0);
    else
      sum += f.value[k] * (r == c ? s(r, r) : s(r, c) + s(c, r));
  }
  return sum;
}

void add_scaled(const BlockEntries& f, double scale, Eigen::MatrixXd& to, bool diagonal) {
  for (int k = 0; k < f.size(); ++k) {
    const int r = f.row[k], c = f.col[k];
    const double v = scale * f.value[k];
    if (diagonal) {
      to(r, 0) += v;
    } else {
      to(r, c) += v;
      if (r != c) to(c, r) += v;
    }
  }
}

double frobenius(const BlockEntries& f) {
  double sum = 0.0;
  for (int k = 0; k < f.size(); ++k)
    sum += (f.row[k] == f.col[k] ? 1.0 : 2.0) * f.value[k] * f.value[k];
  return std::sqrt(sum);
}

}  // namespace

SdpaOperator::SdpaOperator(const SdpaProblem& problem) : m_(problem.m), cost_(problem.c) {
  blocks_.resize(problem.blocks.size());
  std::vector<std::map<int, BlockEntries>> by_constraint(problem.blocks.size());
  for (std::size_t b = 0; b < problem.blocks.size(); ++b) {
    blocks_[b].order = std::abs(problem.blocks[b]);
    blocks_[b].diagonal = problem.blocks[b] < 0;
  }
  for (const SdpaEntry& e : problem.entries) {
    if (e.value == 0.0) continue;
    if (e.matrix == 0)
      add_entry(blocks_[e.block].objective, e);
    else
      add_entry(by_constraint[e.block][e.matrix - 1], e);
  }
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    for (auto& [i, entries] : by_constraint[b]) {
      blocks_[b].constraints.push_back(i);
      blocks_[b].matrices.push_back(std::move(entries));
    }
  }
}

BlockMatrices SdpaOperator::zeros() const {
  BlockMatrices out;
  out.reserve(blocks_.size());
  for (const OperatorBlock& b : blocks_)
    out.push_back(b.diagonal ? Eigen::MatrixXd::Zero(b.order, 1)
                             : Eigen::MatrixXd::Zero(b.order, b.order));
  return out;
}

BlockMatrices SdpaOperator::adjoint(const Eigen::VectorXd& y) const {
  BlockMatrices out = zeros();
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const OperatorBlock& block = blocks_[b];
    for (std::size_t k = 0; k < block.constraints.size(); ++k)
      add_scaled(block.matrices[k], y(block.constraints[k]), out[b], block.diagonal);
  }
  return out;
}

BlockMatrices SdpaOperator::affine(const Eigen::VectorXd& y) const {
  BlockMatrices out = adjoint(y);
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    add_scaled(blocks_[b].objective, -1.0, out[b], blocks_[b].diagonal);
  return out;
}

Eigen::VectorXd SdpaOperator::apply(const BlockMatrices& s) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(m_);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const OperatorBlock& block = blocks_[b];
    for (std::size_t k = 0; k < block.constraints.size(); ++k)
      out(block.constraints[k]) += trace_with(block.matrices[k], s[b], block.diagonal);
  }
  return out;
}

double SdpaOperator::objective(const BlockMatrices& s) const {
  double sum = 0.0;
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    sum += trace_with(blocks_[b].objective, s[b], blocks_[b].diagonal);
  return sum;
}

double SdpaOperator::constraint_norm(int block, int i) const {
  const OperatorBlock& b = blocks_[block];
  const auto at = std::lower_bound(b.constraints.begin(), b.constraints.end(), i);
  if (at == b.constraints.end() || *at != i) return 0.0;
  return frobenius(b.matrices[at - b.constraints.begin()]);
}

double SdpaOperator::objective_norm(int block) const {
  return frobenius(blocks_[block].objective);
}

double inner(const BlockMatrices& a, const BlockMatrices& b) {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += a[k].cwiseProduct(b[k]).sum();
  return sum;
}

double max_abs(const BlockMatrices& a) {
  double out = 0.0;
  for (const Eigen::MatrixXd& block : a)
    if (block.size() > 0) out = std::max(out, block.cwiseAbs().maxCoeff());
  return out;
}

}  // namespace isac::conic
