// The adaptive dual scale: the metric weight 1/scale of y is rebalanced when
// the primal and dual residuals drift apart, at intervals that double after
// each change so that the scale settles instead of oscillating.
#include <algorithm>
#include <cmath>

#include "solvers/conic/solver_workspace.hpp"

namespace isac::conic {

namespace {

// The factor a change must exceed, the largest factor of one change, the
// iterations before the first change, and the range of the scale.
constexpr double kScaleTrigger = 3.0;
constexpr double kScaleMaxStep = 100.0;
constexpr int kScaleMinInterval = 50;
constexpr double kMinScale = 1e-6;
constexpr double kMaxScale = 1e6;

}  // namespace

Solver::Workspace::ScaleSchedule::ScaleSchedule(const ConicProblem& problem)
    : interval(kScaleMinInterval),
      b_norm(problem.b.size() ? problem.b.lpNorm<Eigen::Infinity>() : 0.0),
      c_norm(problem.c.size() ? problem.c.lpNorm<Eigen::Infinity>() : 0.0) {}

// Balances the distances to the primal and dual tolerances: a relatively
// large primal residual asks for a larger scale (less weight on y). The
// residuals are measured against the data norms only, not against the
// termination tolerances, which also grow with the iterate norms: with them a
// runaway iterate hides a growing primal residual and drives the scale to its
// floor. Returns true when the scale changed; the iterate then restarts from
// T(w) in the new metric, with an empty acceleration memory.
bool Solver::Workspace::adapt_scale(int iter, Progress& progress) {
  ScaleSchedule& schedule = progress.scale;
  const IterateQuality& q = progress.quality;
  if (!settings.adaptive_scale || iter - schedule.last_change < schedule.interval ||
      !std::isfinite(q.primal_residual))
    return false;
  const double ratio =
      (q.primal_residual / (1.0 + schedule.b_norm)) / (q.dual_residual / (1.0 + schedule.c_norm));
  const double factor = std::clamp(std::sqrt(ratio), 1.0 / kScaleMaxStep, kScaleMaxStep);
  if (!(std::isfinite(factor) && (factor > kScaleTrigger || factor < 1.0 / kScaleTrigger)))
    return false;
  w = tw;
  change_scale(factor);
  accel->reset();
  progress.accelerated = false;
  schedule.last_change = iter;
  schedule.interval *= 2;
  return true;
}

// Multiplies the scale by factor (within its range), keeping the point (u, v)
// the iterate encodes: w = u + R^-1 v in the new metric.
void Solver::Workspace::change_scale(double factor) {
  const double new_scale = std::clamp(scale * factor, kMinScale, kMaxScale);
  if (new_scale == scale) return;
  const Eigen::VectorXd old_dy = dy;
  scale = new_scale;
  set_weights();
  const Eigen::VectorXd uy = u.segment(n, m);
  w.segment(n, m) = uy + (w.segment(n, m) - uy).cwiseProduct(old_dy).cwiseQuotient(dy);
  refactor();
  ++summary.refactorizations;
}

}  // namespace isac::conic
