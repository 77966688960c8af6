// One solve, in the phases of SCS's scs_solve: start from a point, iterate
// (a safeguarded splitting step, a termination check with its Newton
// attempts, the adaptive scale, Anderson acceleration), and finish with a
// status and the unscaled solution or certificate.
#include <cmath>
#include <cstdio>
#include <limits>

#include "solvers/conic/solver_workspace.hpp"

namespace isac::conic {

namespace {

// Loosening of the tolerances that turns a run stopped by its limits into
// inaccurate rather than max_iters.
constexpr double kInaccurateFactor = 100.0;

}  // namespace

const Summary& Solver::Workspace::run(const ConicSolution* start, bool continue_previous) {
  begin(start, continue_previous);
  Progress progress(problem);
  if (start) {
    // After a small data change the previous solution is near a regular
    // solution of the new problem, where Newton steps converge quadratically
    // and the splitting only linearly.
    const Refinement outcome = refine(embedding_point(*start), progress.quality);
    if (outcome == Refinement::solved) return finish({Status::solved, 0});
    if (outcome == Refinement::moved) accel->reset();
  }
  return finish(iterate(progress));
}

// Applies the data changes made since the last solve and sets the first
// iterate: the last iterate of the previous solve with its acceleration
// memory (continue_previous), the warm point, or the cold start (0, 0, 1).
void Solver::Workspace::begin(const ConicSolution* start, bool continue_previous) {
  solve_start = Clock::now();
  const double setup_ms = summary.setup_ms;
  summary = Summary{};
  summary.setup_ms = setup_ms;
  apply_updates(start != nullptr);
  if (continue_previous) {
    // w is the last iterate of the previous solve, in the same scaled space.
    accel->restart_sequence();
    return;
  }
  if (start) {
    warm_point(*start);
  } else {
    w.setZero();
    w[n + m] = 1.0;
  }
  accel->reset();
}

// The splitting iterations: a step; every check_interval iterations a
// termination check and, when due, a Newton attempt; then either a change of
// the scale, which restarts the sequence, or an accelerated next point.
Solver::Workspace::Stop Solver::Workspace::iterate(Progress& progress) {
  int iter = 0;
  for (; iter < settings.max_iters; ++iter) {
    if (!step(progress)) return {Status::inaccurate, iter};
    if ((iter + 1) % settings.check_interval == 0 || iter + 1 == settings.max_iters) {
      progress.quality = assess_iterate();
      if (const std::optional<Status> done = termination_status(progress.quality, settings))
        return {*done, iter + 1};
      if (refine_iterate(iter, progress)) return {Status::solved, iter + 1};
    }
    if (out_of_time()) return {Status::max_iters, iter + 1};
    progress.last_residual = (w - tw).norm();
    saved = tw;
    if (!adapt_scale(iter, progress)) accelerate(iter, progress);
  }
  return {Status::max_iters, iter};
}

// The splitting step tw = T(w). An accelerated w whose fixed-point residual
// grew by more than the safeguard allows is replaced by the plain step's
// point T(w) of the previous iteration, and the memory is cleared. Returns
// false when the step is not finite.
bool Solver::Workspace::step(Progress& progress) {
  apply_map(w);
  if (progress.accelerated &&
      (w - tw).norm() > settings.acceleration_safeguard * progress.last_residual) {
    w = saved;
    accel->reset();
    progress.accelerated = false;
    ++summary.accelerations_rejected;
    apply_map(w);
  }
  return tw.allFinite();
}

// The residuals, gap and certificates of the current point on the original
// data; leaves its unscaled directions in x, y, s.
IterateQuality Solver::Workspace::assess_iterate() {
  unscale();
  return assess(problem, settings, x, y, s, u[n + m]);
}

void Solver::Workspace::accelerate(int iter, Progress& progress) {
  progress.accelerated = accel->step(w, tw, next);
  w.swap(next);
  if (settings.verbose && iter % 100 == 0)
    std::fprintf(stderr, "iter %6d pres %.3e dres %.3e gap %.3e scale %.2e\n", iter,
                 progress.quality.primal_residual, progress.quality.dual_residual,
                 progress.quality.gap, scale);
}

bool Solver::Workspace::out_of_time() const {
  return settings.time_limit_s > 0.0 && ms_since(solve_start) > 1e3 * settings.time_limit_s;
}

// A run stopped by its limits gets a last Newton attempt, and is inaccurate
// rather than max_iters when within kInaccurateFactor of the tolerances.
const Summary& Solver::Workspace::finish(Stop stop) {
  Status status = stop.status;
  summary.iterations = stop.iterations;
  summary.final_scale = scale;
  IterateQuality quality = assess_iterate();
  if (status == Status::max_iters && !quality.optimal() && u[n + m] > 0.0) {
    IterateQuality refined = quality;
    const Refinement outcome = refine(embedding_point(), refined);
    if (outcome == Refinement::solved) status = Status::solved;
    if (outcome != Refinement::unchanged) quality = refined;
    unscale();
  }
  if (status == Status::max_iters && quality.optimal(kInaccurateFactor))
    status = Status::inaccurate;
  summary.status = unpack(status, quality);
  has_solution = summary.status == Status::solved || summary.status == Status::inaccurate;
  can_continue = has_solution && w.allFinite() && w[n + m] > 0.0;
  summary.solve_ms = ms_since(solve_start);
  return summary;
}

// Writes the solution and the summary's objectives and residuals for the
// status: the normalized certificate y (b'y = -1) of an infeasible problem,
// the normalized ray (x, s) (c'x = -1) of an unbounded one, or the point
// divided by tau. Returns the status, inaccurate when there is no finite
// point to report.
Status Solver::Workspace::unpack(Status status, const IterateQuality& quality) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double tau = u[n + m];
  solution.x = Eigen::VectorXd::Zero(n);
  solution.y = Eigen::VectorXd::Zero(m);
  solution.s = Eigen::VectorXd::Zero(m);
  if (status == Status::infeasible) {
    solution.y = y / -problem.b.dot(y);
    summary.primal_objective = summary.dual_objective = kInf;
    summary.primal_residual = summary.gap = 0.0;
    summary.dual_residual = (problem.a.transpose() * solution.y).lpNorm<Eigen::Infinity>();
  } else if (status == Status::unbounded) {
    const double ray_scale = -problem.c.dot(x);
    solution.x = x / ray_scale;
    solution.s = s / ray_scale;
    summary.primal_objective = summary.dual_objective = -kInf;
    summary.primal_residual = (problem.a * solution.x + solution.s).lpNorm<Eigen::Infinity>();
  } else if (tau > 0.0 && std::isfinite(quality.primal_residual)) {
    solution.x = x / tau;
    solution.y = y / tau;
    solution.s = s / tau;
    summary.primal_objective = quality.primal_objective;
    summary.dual_objective = quality.dual_objective;
    summary.primal_residual = quality.primal_residual;
    summary.dual_residual = quality.dual_residual;
    summary.gap = quality.gap;
  } else {
    status = Status::inaccurate;
    summary.primal_residual = summary.dual_residual = summary.gap = kInf;
  }
  if (!solution.x.allFinite() || !solution.y.allFinite() || !solution.s.allFinite()) {
    solution.x.setZero();
    solution.y.setZero();
    solution.s.setZero();
    status = Status::inaccurate;
  }
  return status;
}

}  // namespace isac::conic
