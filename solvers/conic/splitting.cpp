// The scaled problem the splitting runs on: its metric R = diag(rho_x I,
// diag(dy), 1), the factored linear system, one application of the
// Douglas-Rachford map, and points moved between the scaled and the original
// spaces.
#include <algorithm>

#include "solvers/conic/solver_workspace.hpp"

namespace isac::conic {

namespace {

// The metric weight of the zero-cone rows relative to the other rows: the
// equalities are enforced more tightly than the cone rows.
constexpr double kZeroRowWeight = 1e-3;

}  // namespace

void Solver::Workspace::set_weights() {
  dy = Eigen::VectorXd::Constant(m, 1.0 / scale);
  dy.head(problem.cone.zero).setConstant(kZeroRowWeight / scale);
}

void Solver::Workspace::refactor() {
  kkt->factor(settings.rho_x, dy);
  solve_p();
}

// p = Q^-1 h depends on the scaled b and c but needs no new factorization.
void Solver::Workspace::solve_p() {
  p.resize(n + m);
  p.head(n) = c_hat;
  p.tail(m) = b_hat;
  kkt->solve_q(p);
  hp = c_hat.dot(p.head(n)) + b_hat.dot(p.tail(m));
}

// With fresh_scales the b and c scale factors are chosen for the current
// data; without, the previous ones are kept (a warm re-solve stays in the
// scaled space its iterate and acceleration memory live in).
void Solver::Workspace::scale_vectors(bool fresh_scales) {
  if (settings.normalize && fresh_scales) choose_vector_scales(problem.b, problem.c, scaling);
  b_hat = problem.b.cwiseProduct(scaling.row) * scaling.b_scale;
  c_hat = problem.c.cwiseProduct(scaling.col) * scaling.c_scale;
}

void Solver::Workspace::apply_updates(bool warm) {
  const bool fresh = !warm;
  if (matrix_stale) {
    if (fresh)
      scaling =
          ruiz_scaling(problem.a, problem.cone, settings.normalize ? settings.normalize_passes : 0);
    a_hat = scale_matrix(problem.a, scaling);
    kkt->set_matrix_values(a_hat);
  }
  if (matrix_stale || vectors_stale) scale_vectors(fresh);
  // A cold solve starts from the configured scale so that its result does
  // not depend on earlier solves; a warm one keeps the scale it adapted to.
  const bool rescale = fresh && scale != settings.scale;
  if (rescale) {
    scale = settings.scale;
    set_weights();
  }
  if (matrix_stale || rescale)
    refactor();
  else if (vectors_stale)
    solve_p();
  matrix_stale = vectors_stale = false;
}

// One application of the splitting map: tw = T(w), leaving the projected
// point in u and the slack estimate in s_hat / kappa.
void Solver::Workspace::apply_map(const Eigen::VectorXd& from) {
  const int dim = n + m;
  rhs.head(n) = settings.rho_x * from.head(n);
  rhs.segment(n, m) = dy.cwiseProduct(from.segment(n, m));
  const double mu_tau = from[dim];
  kkt->solve_q(rhs.head(dim));
  const double h_z = c_hat.dot(rhs.head(n)) + b_hat.dot(rhs.segment(n, m));
  const double tau = (mu_tau + h_z) / (1.0 + hp);
  ut.head(dim) = rhs.head(dim) - tau * p;
  ut[dim] = tau;
  u = 2.0 * ut - from;
  s_hat = u.segment(n, m);
  project_dual_cone(problem.cone, u.segment(n, m), cones);
  s_hat = dy.cwiseProduct(u.segment(n, m) - s_hat);
  const double tau_pre = u[dim];
  u[dim] = std::max(tau_pre, 0.0);
  kappa = u[dim] - tau_pre;
  tw = from + settings.alpha * (u - ut);
}

// The unscaled directions of the current projected point, into x, y, s.
void Solver::Workspace::unscale() {
  x = u.head(n).cwiseProduct(scaling.col) / scaling.b_scale;
  y = u.segment(n, m).cwiseProduct(scaling.row) / scaling.c_scale;
  s = s_hat.cwiseQuotient(scaling.row) / scaling.b_scale;
}

// The splitting iterate w = u + R^-1 v of a candidate solution.
void Solver::Workspace::warm_point(const ConicSolution& start) {
  const int dim = n + m;
  w.resize(dim + 1);
  w.head(n) = start.x.cwiseQuotient(scaling.col) * scaling.b_scale;
  const Eigen::VectorXd y_hat = start.y.cwiseQuotient(scaling.row) * scaling.c_scale;
  const Eigen::VectorXd s_scaled = start.s.cwiseProduct(scaling.row) * scaling.b_scale;
  w.segment(n, m) = y_hat + s_scaled.cwiseQuotient(dy);
  w[dim] = 1.0;
}

// The embedding point z = u - v of the current projected iterate.
Eigen::VectorXd Solver::Workspace::embedding_point() const {
  const int dim = n + m;
  Eigen::VectorXd z = u;
  z.segment(n, m) -= s_hat;
  z[dim] = u[dim] - kappa;
  return z;
}

// The embedding point of a candidate solution, in the scaled space.
Eigen::VectorXd Solver::Workspace::embedding_point(const ConicSolution& start) const {
  Eigen::VectorXd z(n + m + 1);
  z.head(n) = start.x.cwiseQuotient(scaling.col) * scaling.b_scale;
  z.segment(n, m) = start.y.cwiseQuotient(scaling.row) * scaling.c_scale -
                    start.s.cwiseProduct(scaling.row) * scaling.b_scale;
  z[n + m] = 1.0;
  return z;
}

}  // namespace isac::conic
