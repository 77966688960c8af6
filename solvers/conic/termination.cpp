#include "solvers/conic/termination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isac::conic {

namespace {

double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0;
}

}  // namespace

IterateQuality assess(const ConicProblem& problem, const Settings& settings,
                      const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& s,
                      double tau) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  IterateQuality q;
  const Eigen::VectorXd ax = problem.a * x;
  const Eigen::VectorXd aty = problem.a.transpose() * y;
  const double cx = problem.c.dot(x);
  const double by = problem.b.dot(y);
  const double b_norm = inf_norm(problem.b);
  const double c_norm = inf_norm(problem.c);

  q.infeasibility = by < 0.0 ? inf_norm(aty) * std::max(b_norm, 1e-12) / -by : kInf;
  q.unboundedness = cx < 0.0 ? inf_norm(ax + s) * std::max(c_norm, 1e-12) / -cx : kInf;

  if (!(tau > 0.0)) {
    q.primal_residual = q.dual_residual = q.gap = kInf;
    return q;
  }
  const double inv = 1.0 / tau;
  q.primal_residual = inf_norm(ax + s - tau * problem.b) * inv;
  q.dual_residual = inf_norm(aty + tau * problem.c) * inv;
  q.primal_objective = cx * inv;
  q.dual_objective = -by * inv;
  q.gap = std::abs(cx + by) * inv;
  q.primal_tolerance = settings.eps_abs +
                       settings.eps_rel * std::max({inf_norm(ax) * inv, inf_norm(s) * inv, b_norm});
  q.dual_tolerance = settings.eps_abs + settings.eps_rel * std::max(inf_norm(aty) * inv, c_norm);
  q.gap_tolerance = settings.eps_abs + settings.eps_rel * std::max(std::abs(q.primal_objective),
                                                                   std::abs(q.dual_objective));
  return q;
}

}  // namespace isac::conic
