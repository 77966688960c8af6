#include "solvers/conic/summary.hpp"

#include <cstdio>

namespace isac::conic {

std::string to_string(Status status) {
  switch (status) {
    case Status::solved:
      return "solved";
    case Status::infeasible:
      return "infeasible";
    case Status::unbounded:
      return "unbounded";
    case Status::max_iters:
      return "max_iters";
    case Status::inaccurate:
      return "inaccurate";
    case Status::unsolved:
      return "unsolved";
  }
  return "unknown";
}

std::string to_string(Phase phase) {
  return phase == Phase::interior_point ? "interior point" : "splitting";
}

std::string Summary::brief() const {
  char line[320];
  std::snprintf(line, sizeof line,
                "%s after %d iterations (%d refinement steps): pobj %.9g dobj %.9g pres %.2e dres "
                "%.2e gap %.2e "
                "setup %.3f ms solve %.3f ms",
                to_string(status).c_str(), iterations, refinement_steps, primal_objective,
                dual_objective, primal_residual, dual_residual, gap, setup_ms, solve_ms);
  return line;
}

}  // namespace isac::conic
