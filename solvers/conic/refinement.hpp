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
// LSQR; here they are reduced to a symmetric positive definite system in x
// alone (see solve_newton), factored by the sparse LDL', so that one step
// costs about as much as a few splitting iterations even when the cone has
// dozens of Hermitian 8x8 blocks.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/cone_derivative.hpp"
#include "solvers/conic/ldl_factor.hpp"
#include "solvers/conic/problem.hpp"

namespace isac::conic {

class ResidualMap {
 public:
  // Keeps references: the data must outlive the map, and refresh() must
  // follow a change of their values. Newton systems are only solved when
  // every cone block has at most max_block_rows rows.
  ResidualMap(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
              const ConeSpec& cone, int max_block_rows);

  // Whether the cone's blocks are small enough for solve_newton().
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
  // Both act at the point of the last evaluate().
  Eigen::VectorXd apply_newton(const Eigen::VectorXd& d);
  // Solves the Newton system in place; false when it is numerically singular.
  bool solve_newton(Eigen::VectorXd& rhs);
  // solve_newton(-N(z)) at the point of the last evaluate(), into direction:
  // the y rows of -N(z) are known in the eigenbases from a_eigen, b_eigen
  // and the eigenvalues of z, so that they need no basis change.
  bool newton_direction(Eigen::VectorXd& direction);

  // Exchanges the current point with the one set aside: before trial
  // evaluations, and again to return to the point, with its decompositions
  // and factored Newton matrix, instead of evaluating it anew.
  void swap_kept();

 private:
  // The rows of y whose derivative is one dense block (a single row for the
  // zero and nonnegative cones), the x indices A couples them to, and those
  // rows of A, dense. At a point the block's derivative is
  // T diag(weight) T' (an orthonormal eigenbasis, weights in [0, 1]);
  // a_eigen = T' a, b_eigen = T' b; slack = max(1 - weight, kPenalty),
  // gain = weight / slack.
  struct RowGroup {
    RowGroup(int first_row, int row_count, int block_index)
        : first(first_row), rows(row_count), block(block_index) {}
    int first = 0, rows = 1;
    int block = -1;  // DualConeDerivative block, or -1 for a scalar row
    std::vector<int> coupled;
    Eigen::MatrixXd a;           // rows x coupled.size()
    std::vector<int> positions;  // of coupled x coupled in the reduced matrix's values
    Eigen::MatrixXd a_eigen;
    Eigen::VectorXd b_eigen, weight, slack, gain;
  };

  void build_pattern();
  void decompose_derivative();
  // The x and y parts of the Newton system scaled by |w|,
  //   A' P dy = r_x,  -A dx + (I - P) dy = r_y,
  // with y in eigen coordinates (r_t, d_t), solved approximately through the
  // factored reduced matrix.
  void solve_reduced(const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_t, Eigen::VectorXd& dx,
                     Eigen::VectorXd& d_t);
  // The Newton solve from its scaled right-hand side (r_x, r_t, r_tau), into
  // out (size n + m + 1).
  bool solve_scaled(const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_t, double r_tau,
                    Eigen::VectorXd& out);
  // The entries of x a group couples.
  static void gather(const RowGroup& g, const Eigen::VectorXd& x, Eigen::VectorXd& out);
  // T' and T of a group on each column of `in` (the identity on a scalar row).
  void change_basis(const RowGroup& g, const Eigen::Ref<const Eigen::MatrixXd>& in,
                    Eigen::Ref<Eigen::MatrixXd> out, bool into) const;
  // P d on the y rows.
  Eigen::VectorXd derivative_times(const Eigen::Ref<const Eigen::VectorXd>& d) const;

  const SparseMatrix& a_;
  const Eigen::VectorXd& b_;
  const Eigen::VectorXd& c_;
  const ConeSpec& cone_;
  int n_, m_;
  bool assembles_ = true;
  std::vector<RowGroup> groups_;
  std::shared_ptr<const LdlSymbolic> symbolic_;
  std::unique_ptr<LdlFactor> factor_;
  std::vector<double> reduced_values_;
  std::vector<int> diagonal_;  // positions of the diagonal in reduced_values_
  // What evaluate() records of a point; kept_ is the one swap_kept() set
  // aside.
  struct Point {
    DualConeDerivative cone_derivative;
    Eigen::VectorXd projected, value;
    double w = 0.0;  // z_tau
    bool decomposed = false, factored = false;
  };
  DualConeDerivative cone_derivative_;
  Eigen::VectorXd projected_, value_;
  double w_ = 0.0;  // z_tau
  Point kept_;
  bool decomposed_ = false;  // the groups hold the derivative at the last point
  bool factored_ = false;
};

struct RefinementStep {
  bool improved = false;
  double norm_before = 0.0;
  double norm_after = 0.0;
};

// One Newton step from z, which map must have been evaluated at: solves the
// Newton system, then halves the step up to `backtracks` times until ||N||
// falls below `ceiling` (when 0, ||N|| at z: a monotone step; a nonmonotone
// line search passes the largest of the last few norms). On success
// (`improved`) z moves and map holds the new point; otherwise both stay.
RefinementStep refinement_step(ResidualMap& map, Eigen::VectorXd& z, double ceiling = 0.0,
                               int backtracks = 8);

}  // namespace isac::conic
