#pragma once
// SDPLIB problems with their optima (data/sdplib/README.md: the CSDP column
// where given, else the SDPLIB table) and the solve routine the fast and the
// slow test programs share.
#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "solvers/conic/sdpa_solve.hpp"

namespace isac::conic::test {

struct SdplibCase {
  const char* name;
  double optimum;
  // Relative precision of the reference: 1e-5, or coarser when the table
  // gives fewer digits (half a unit of its last digit).
  double tolerance;
};

inline void solve_sdplib(const SdplibCase& c) {
  const std::string path = std::string(ISAC_DATA_DIR) + "/sdplib/" + c.name + ".dat-s";
  Settings settings;
  // The criterion is the objective within 1e-5 of the optimum; residuals and
  // gap at 1e-6 (relative) meet it with margin, and each further decade costs
  // a first-order method thousands of iterations on the harder problems.
  settings.eps_abs = settings.eps_rel = 1e-6;
  settings.time_limit_s = 55.0;
  // As `isac sdp` does: the gpp and qap problems have no interior dual
  // point, which the presolve removes (facial_reduction.hpp).
  const Summary s = solve_sdpa(read_sdpa(path), settings).summary;
  const double objective = 0.5 * (s.primal_objective + s.dual_objective);
  const double error = std::abs(objective - c.optimum) / std::max(1.0, std::abs(c.optimum));
  INFO(c.name << ": " << s.brief() << " relative error " << error);
  CHECK((s.status == Status::solved || s.status == Status::inaccurate));
  CHECK(error <= std::max(1e-5, c.tolerance));
  CHECK(s.setup_ms + s.solve_ms < 60e3);
}

}  // namespace isac::conic::test
