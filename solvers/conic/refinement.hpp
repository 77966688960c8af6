#pragma once
// Newton refinement on the residual map of the homogeneous self-dual
// embedding, after Busseti, Moursi and Boyd, "Solution refinement at regular
// points of conic problems" (2019). With Q the skew-symmetric embedding
// matrix [[0, A', c], [-A, 0, b], [-c', -b', 0]] and C = R^n x K* x R+, a
// point z = u - v (u in C, v in C*, u'v = 0) solves the embedding iff
//   R(z) = Q Pi_C(z) - Pi_C(z) + z = 0,
// and the normalized map N(z) = R(z) / |z_tau| vanishes only at solutions with
// tau > 0. Near a regular solution Newton steps on N converge quadratically,
// which is what a first-order method lacks for its last digits and after a
// small change of the data. Busseti et al. solve the Newton systems with
// LSQR; here they are assembled (the cone blocks are small) and factored by
// a sparse LU, which on the beamforming shapes costs a few splitting
// iterations per step.
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/cone_derivative.hpp"
#include "solvers/conic/problem.hpp"
#include "solvers/conic/sparse_lu.hpp"

namespace isac::conic {

class ResidualMap {
 public:
  // Keeps references: the data must outlive the map, and refresh() must
  // follow a change of their values. Newton matrices are only assembled when
  // every cone block has at most max_block_rows rows.
  ResidualMap(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
              const ConeSpec& cone, int max_block_rows);

  // Whether the cone's blocks are small enough for newton_matrix().
  bool assembles() const { return assembles_; }
  // Rereads the values of A and b (same pattern) after they changed.
  void refresh();

  // Evaluates N at z (size n + m + 1) and records the derivative there;
  // returns ||N(z)|| (infinite when z_tau = 0).
  double evaluate(const Eigen::VectorXd& z);
  // Pi_C(z) = (x, y, tau) of the last evaluate().
  const Eigen::VectorXd& projected() const { return projected_; }
  const Eigen::VectorXd& value() const { return value_; }

  // D N(z) is singular: N is homogeneous of degree 0 (N(a z) = N(z)), so
  // D N z = 0, and the tau column is a combination of the others. The Newton
  // matrix is D N(z) with that column replaced by e_tau: square and, at a
  // regular point, invertible. Its solution for -N(z), with the last entry
  // (the residual left in the tau row) dropped, is a step with dz_tau = 0.
  // The pattern is the same at every z.
  const SparseMatrix& newton_matrix();

 private:
  // The rows of y whose derivative is one dense block (a single row for the
  // zero and nonnegative cones), the x indices A couples them to, and those
  // rows of A and b, dense.
  struct RowGroup {
    int first = 0, rows = 1;
    int block = -1;  // DualConeDerivative block, or -1 for a scalar row
    std::vector<int> coupled;
    Eigen::MatrixXd a;  // rows x coupled.size()
    Eigen::VectorXd b;
  };

  void build_pattern();

  const SparseMatrix& a_;
  const Eigen::VectorXd& b_;
  const Eigen::VectorXd& c_;
  const ConeSpec& cone_;
  int n_, m_;
  bool assembles_ = true;
  std::vector<RowGroup> groups_;
  std::vector<int> row_group_;  // the group of each row of y
  SparseMatrix newton_;
  DualConeDerivative cone_derivative_;
  Eigen::VectorXd projected_, value_;
  double w_ = 0.0;  // z_tau
};

struct RefinementStep {
  bool improved = false;
  double norm_before = 0.0;
  double norm_after = 0.0;
};

// One Newton step from z, which map must have been evaluated at: solves the
// Newton system with lu (which keeps its analysis while the pattern stays),
// then halves the step up to `backtracks` times until ||N|| decreases. On
// improvement z moves and map holds the new point; otherwise both stay.
RefinementStep refinement_step(ResidualMap& map, Eigen::VectorXd& z, SparseLu& lu,
                               int backtracks = 8);

}  // namespace isac::conic
