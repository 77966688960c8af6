#pragma once
// The projection onto the dual cone K* together with its derivative, for
// Newton steps on the embedding's residual map (refinement.hpp). The
// derivative is block diagonal: a scalar on each zero and nonnegative row, a
// symmetric block per second-order and PSD cone, known through its
// eigenbasis.
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/cones.hpp"
#include "solvers/conic/hermitian_basis.hpp"

namespace isac::conic {

class DualConeDerivative {
 public:
  // Projects z onto K* into `projected` and records what the derivative at z
  // needs (eigen decompositions, second-order cone directions).
  void evaluate(const ConeSpec& cone, const Eigen::Ref<const Eigen::VectorXd>& z,
                Eigen::Ref<Eigen::VectorXd> projected);
  // The derivative on the rows of the zero and nonnegative cones: diagonal,
  // 1 on the zero rows (K* is free there), 0 or 1 on the others.
  double scalar_row(int row) const {
    return row < cone_.zero ? 1.0 : nonneg_active_[row - cone_.zero];
  }
  // The derivative of matrix block k (the second-order cones, then the PSD
  // blocks, then the Hermitian ones, in row order after the scalar rows) is
  // T diag(weights) T' with T orthonormal and weights in [0, 1]. T is not
  // formed: change_basis applies T' (into the eigenbasis) or T (back) to
  // each column of `in`, at the cost of two matrix products for a PSD block.
  void block_weights(int k, Eigen::VectorXd& out) const;
  void change_basis(int k, const Eigen::Ref<const Eigen::MatrixXd>& in,
                    Eigen::Ref<Eigen::MatrixXd> out, bool into) const;
  // T'(z - Pi(z)) on block k without a basis change where the eigenbasis
  // diagonalizes z (a PSD block: the packed diag(min(lambda, 0))); false for
  // the second-order cones, whose callers use change_basis.
  bool residual_coordinates(int k, Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  // A PSD block X = V diag(lambda) V^H: D Pi[H] = V (B o (V^H H V)) V^H with
  // B_ij = 1 on positive pairs, 0 on non-positive ones, and
  // lambda_i / (lambda_i - lambda_j) between a positive lambda_i and a
  // non-positive lambda_j.
  struct RealBlock {
    Eigen::MatrixXd vectors, weights;
    Eigen::VectorXd values;
  };
  struct ComplexBlock {
    HermitianBasis basis;
    Eigen::MatrixXd weights;
    Eigen::VectorXd values;
  };
  // A second-order cone (t, x) outside K and -K: D Pi = 1/2 [[1, e'],
  // [e, (1 + t/r) I - (t/r) e e']] with r = ||x||, e = x / r.
  struct SocBlock {
    enum class Kind { identity, zero, boundary } kind = Kind::identity;
    Eigen::VectorXd direction;  // e
    double ratio = 0.0;         // t / r
  };

  ConeSpec cone_;
  Eigen::VectorXd nonneg_active_;  // 1 where z > 0
  std::vector<SocBlock> soc_;
  std::vector<RealBlock> psd_;
  std::vector<ComplexBlock> hpsd_;
  // Products of the basis changes (no allocation per call; an instance
  // serves one solver at a time).
  mutable Eigen::MatrixXd real_scratch_[2];
};

}  // namespace isac::conic
