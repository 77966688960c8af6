#pragma once
// The multiplier searches of the closed-form steps and of the energy
// coupling: the least mu >= 0 with f(mu) <= budget for a continuous f that
// decreases in mu (a power or an energy as a function of its price).
#include <functional>

namespace isac::beamforming {

struct RootSettings {
  double relative_tolerance = 1e-10;  // on the bracket [lo, hi] of mu
  int max_evaluations = 200;
};

// Returns 0 when f(0) <= budget. Otherwise brackets the root by doubling from
// `initial_hi` and shrinks the bracket (Illinois false position on log mu with
// bisection safeguards); the result is the upper end, where f <= budget holds.
// `f` must tend to a value <= budget as mu grows (the caller checks that).
double least_feasible_multiplier(const std::function<double(double)>& f, double budget,
                                 double initial_hi, const RootSettings& s = {});

}  // namespace isac::beamforming
