#pragma once
// Residuals, objectives and certificates of an iterate of the embedding,
// evaluated on the original (unscaled) data, and the status they end a solve
// with.
#include <algorithm>
#include <optional>

#include <Eigen/Core>

#include "solvers/conic/problem.hpp"
#include "solvers/conic/settings.hpp"
#include "solvers/conic/summary.hpp"

namespace isac::conic {

struct IterateQuality {
  double primal_residual = 0.0;  // ||Ax + s - b||_inf
  double dual_residual = 0.0;    // ||A'y + c||_inf
  double primal_objective = 0.0;
  double dual_objective = 0.0;
  double gap = 0.0;
  double primal_tolerance = 0.0;  // eps_abs + eps_rel * (scale of the terms)
  double dual_tolerance = 0.0;
  double gap_tolerance = 0.0;
  double infeasibility = 0.0;  // ||A'y||/(-b'y) of the direction y (inf if b'y >= 0)
  double unboundedness = 0.0;  // ||Ax + s||/(-c'x) of the direction (x, s)

  // How many times the tolerances the worst of the three measures is.
  double distance() const {
    return std::max(
        {primal_residual / primal_tolerance, dual_residual / dual_tolerance, gap / gap_tolerance});
  }
  bool optimal(double loosen = 1.0) const {
    return primal_residual <= loosen * primal_tolerance &&
           dual_residual <= loosen * dual_tolerance && gap <= loosen * gap_tolerance;
  }
};

// (x, y, s) are the directions of the embedding, unscaled; tau > 0 makes them
// a candidate solution after division.
IterateQuality assess(const ConicProblem& problem, const Settings& settings,
                      const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& s,
                      double tau);

// The status an assessed iterate ends the solve with: solved within the
// tolerances, else infeasible or unbounded when its certificate is within
// eps_infeas; none while the iterations should go on. Inline: it runs at
// every check, where a call's cost shows on the smallest problems.
inline std::optional<Status> termination_status(const IterateQuality& quality,
                                                const Settings& settings) {
  if (quality.optimal()) return Status::solved;
  if (quality.infeasibility <= settings.eps_infeas) return Status::infeasible;
  if (quality.unboundedness <= settings.eps_infeas) return Status::unbounded;
  return std::nullopt;
}

}  // namespace isac::conic
