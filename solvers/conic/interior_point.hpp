#pragma once
// A primal-dual interior-point method for SDPA problems with real symmetric
// and diagonal blocks, the second phase of solve_sdpa (sdpa_solve.hpp) for
// the problems the first-order splitting does not finish: badly conditioned
// ones (control*) and ones whose iterations are many and costly (arch0,
// ss30). Each iteration costs a dense m x m Schur complement and its
// Cholesky factor, so it is no use for the large, cheap ISAC shapes.
//
// In SDPA's terms, with X = sum_i F_i x_i - F_0 (the slack of (P)) and Y of
// (D): infeasible start, the HKM direction (Y X -> mu I linearized as
// dY = mu X^-1 - Y - sym(Y dX X^-1)), Mehrotra's predictor-corrector, and
// separate primal and dual steps of 0.95 of the way to the boundary, found
// from the eigenvalues of L^-1 dY L^-T (L the Cholesky factor of Y).
#include <vector>

#include <Eigen/Core>

#include "solvers/conic/sdpa_format.hpp"
#include "solvers/conic/settings.hpp"
#include "solvers/conic/summary.hpp"

namespace isac::conic {

struct InteriorPointResult {
  // phase interior_point; iterations and interior_point_iterations both the
  // interior-point iterations; solve_ms the whole phase. Status solved when
  // the relative residuals and gap below are within settings.eps_rel,
  // inaccurate within 100 times that, else max_iters (iteration or time
  // limit, or no more progress). It never claims infeasibility. Residuals
  // in SDPA's terms: primal_residual the largest entry of
  // sum F_i x_i - F_0 - X, dual_residual max |c_i - tr(F_i Y)|, gap
  // |c'x - tr(F_0 Y)|.
  Summary summary;
  Eigen::VectorXd x;               // (P), size m: the best iterate seen
  std::vector<Eigen::MatrixXd> y;  // (D), in the layout of sdpa_dual
};

// settings: eps_rel (relative tolerance on the residuals, scaled by 1 + the
// data's largest entry, and on the gap, scaled by 1 + |objectives|) and
// time_limit_s (0: none); at most kMaxInteriorPointIterations iterations.
inline constexpr int kMaxInteriorPointIterations = 150;
// Whether an iteration's dense work fits: M takes m^2 doubles and its factor
// m^3 / 3 operations, each PSD block of order n dense n x n products. The
// bounds (m <= 3000, n <= 1000: about 72 MB for M, seconds per iteration)
// keep a problem the phase cannot finish in time from taking the memory and
// time the splitting would have used.
bool interior_point_affordable(const SdpaProblem& problem);
InteriorPointResult solve_interior_point(const SdpaProblem& problem, const Settings& settings);

}  // namespace isac::conic
