#pragma once
// The SDPA data regrouped by block for the interior-point phase: the linear
// map S -> (tr(F_i S))_i and its adjoint y -> sum_i y_i F_i on block-diagonal
// matrices kept in the layout of sdpa_dual (sdpa_format.hpp): a symmetric
// n x n matrix per PSD block, an n x 1 column of the diagonal per LP block.
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/sdpa_format.hpp"

namespace isac::conic {

using BlockMatrices = std::vector<Eigen::MatrixXd>;

// One F_i restricted to one block: its entries with row <= col, as read.
struct BlockEntries {
  std::vector<int> row, col;
  std::vector<double> value;
  int size() const { return static_cast<int>(value.size()); }
};

struct OperatorBlock {
  int order = 0;
  bool diagonal = false;
  BlockEntries objective;              // F_0
  std::vector<int> constraints;        // 0-based i of the F_i with entries here, ascending
  std::vector<BlockEntries> matrices;  // parallel to constraints
};

class SdpaOperator {
 public:
  explicit SdpaOperator(const SdpaProblem& problem);

  int constraints() const { return m_; }
  const Eigen::VectorXd& cost() const { return cost_; }  // c of (P)
  const std::vector<OperatorBlock>& blocks() const { return blocks_; }

  // Zero blocks in this layout.
  BlockMatrices zeros() const;
  // sum_i y_i F_i - F_0.
  BlockMatrices affine(const Eigen::VectorXd& y) const;
  // sum_i y_i F_i.
  BlockMatrices adjoint(const Eigen::VectorXd& y) const;
  // (tr(F_i S))_i; S need not be symmetric (tr(F_i S) = tr(F_i sym(S))).
  Eigen::VectorXd apply(const BlockMatrices& s) const;
  // tr(F_0 S).
  double objective(const BlockMatrices& s) const;
  // Largest Frobenius norm of the F_i (i >= 1) and of F_0 within one block.
  double constraint_norm(int block, int i) const;
  double objective_norm(int block) const;

 private:
  int m_ = 0;
  Eigen::VectorXd cost_;
  std::vector<OperatorBlock> blocks_;
};

// sum over blocks of <a, b> (trace inner product; diagonal blocks as vectors).
double inner(const BlockMatrices& a, const BlockMatrices& b);
// Largest absolute entry over all blocks.
double max_abs(const BlockMatrices& a);

}  // namespace isac::conic
