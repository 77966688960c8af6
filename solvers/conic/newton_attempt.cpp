// Newton refinement of the splitting's point (refinement.hpp): when an
// attempt is due, the attempt itself, and making its result the current point.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "solvers/conic/solver_workspace.hpp"

namespace isac::conic {

namespace {

// The cut of ||N|| an unfinished attempt must make to be kept.
constexpr double kAdoptGain = 0.1;
// The nonmonotone line search's memory.
constexpr int kNewtonWindow = 3;

}  // namespace

// Attempts from the splitting's iterate: once within refine_trigger of the
// tolerances, then whenever the splitting has come ten times closer than at
// the last failed attempt, or has run twice as many iterations. Returns true
// when the attempt solved the problem.
bool Solver::Workspace::refine_iterate(int iter, Progress& progress) {
  const double distance = progress.quality.distance();
  RefinementSchedule& next = progress.refinement;
  const bool due = distance <= settings.refine_trigger && u[n + m] > 0.0 &&
                   (distance <= next.distance || iter >= next.iteration);
  if (!due) return false;
  const Refinement outcome = refine(embedding_point(), progress.quality);
  if (outcome == Refinement::solved) return true;
  if (outcome == Refinement::moved) {
    tw = w;
    accel->reset();
    progress.accelerated = false;
  }
  next.iteration = 2 * iter + 10;
  next.distance = 0.1 * std::min(distance, progress.quality.distance());
  return false;
}

// The residual map of the scaled problem, built at the first attempt; null
// when refinement is off or the cone has blocks beyond refine_max_block_rows.
ResidualMap* Solver::Workspace::newton_map() {
  if (settings.refine_steps == 0) return nullptr;
  if (!residual_map)
    residual_map.emplace(a_hat, b_hat, c_hat, problem.cone, settings.refine_max_block_rows);
  return residual_map->assembles() ? &*residual_map : nullptr;
}

// Up to settings.refine_steps Newton steps from z, each assessed as the
// current point. The line search is nonmonotone (Grippo, Lampariello and
// Lucidi): a step must only fall below the largest of the last kNewtonWindow
// norms, since where the active set changes a monotone search takes short
// steps that each gain little, and full steps through such a bump reach the
// quadratic phase sooner. The attempt ends when kNewtonWindow steps in a row
// bring no gain of refine_gain on the best norm. An unfinished attempt is
// kept only if it cut ||N|| by kAdoptGain: a point that is merely better than
// the splitting iterate would cost the acceleration its memory, and Newton
// steps far from the solution often stall on a wrong active set.
Solver::Workspace::Refinement Solver::Workspace::refine(Eigen::VectorXd z,
                                                        IterateQuality& quality) {
  ResidualMap* map = newton_map();
  if (!map) return Refinement::unchanged;
  map->refresh();
  const double start_norm = map->evaluate(z);
  if (!std::isfinite(start_norm)) return Refinement::unchanged;
  const Eigen::VectorXd saved_u = u, saved_s = s_hat, saved_w = w;
  const double saved_kappa = kappa;
  const IterateQuality saved_quality = quality;
  std::array<double, kNewtonWindow> recent;
  recent.fill(start_norm);
  double norm = start_norm, best = start_norm;
  int without_gain = 0;
  bool moved = false;
  for (int k = 0; k < settings.refine_steps; ++k) {
    const double ceiling = *std::max_element(recent.begin(), recent.end());
    const RefinementStep step = refinement_step(*map, z, ceiling);
    ++summary.refinement_steps;
    if (settings.verbose)
      std::fprintf(stderr, "refine: |N| %.3e -> %.3e (%s)\n", step.norm_before, step.norm_after,
                   step.improved ? "taken" : "rejected");
    if (!step.improved) break;
    norm = step.norm_after;
    recent[k % kNewtonWindow] = norm;
    adopt(*map, z);
    moved = true;
    quality = assess_iterate();
    if (quality.optimal()) return Refinement::solved;
    if (norm < settings.refine_gain * best) {
      best = norm;
      without_gain = 0;
    } else if (++without_gain >= kNewtonWindow) {
      break;
    }
    if (out_of_time()) break;
  }
  if (moved && norm > kAdoptGain * start_norm) {
    u = saved_u;
    s_hat = saved_s;
    w = saved_w;
    kappa = saved_kappa;
    quality = saved_quality;
    moved = false;
  }
  return moved ? Refinement::moved : Refinement::unchanged;
}

// Makes the refined point z the current one: its projection u, slack and
// kappa, and the splitting iterate w = u + R^-1 v that encodes them.
void Solver::Workspace::adopt(const ResidualMap& map, const Eigen::VectorXd& z) {
  const int dim = n + m;
  u = map.projected();
  s_hat = u.segment(n, m) - z.segment(n, m);
  kappa = u[dim] - z[dim];
  w = u;
  w.segment(n, m) += s_hat.cwiseQuotient(dy);
  w[dim] += kappa;
}

}  // namespace isac::conic
