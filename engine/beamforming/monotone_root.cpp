#include "engine/beamforming/monotone_root.hpp"

#include <cmath>

namespace isac::beamforming {

double least_feasible_multiplier(const std::function<double(double)>& f, double budget,
                                 double initial_hi, const RootSettings& s) {
  if (f(0.0) <= budget) return 0.0;
  int evaluations = 1;
  double hi = initial_hi > 0 ? initial_hi : 1.0;
  double f_hi = f(hi);
  ++evaluations;
  double lo = 0.0, f_lo = INFINITY;
  while (f_hi > budget && evaluations < s.max_evaluations) {
    lo = hi;
    f_lo = f_hi;
    hi *= 4;
    f_hi = f(hi);
    ++evaluations;
  }
  if (lo == 0.0) {
    // The root lies in (0, hi]: find a lower end by shrinking.
    lo = hi;
    f_lo = f_hi;
    while (f_lo <= budget && evaluations < s.max_evaluations && lo > 1e-300) {
      hi = lo;
      f_hi = f_lo;
      lo /= 4;
      f_lo = f(lo);
      ++evaluations;
    }
    if (f_lo <= budget) return lo;
  }
  // Invariant: f(lo) > budget >= f(hi). False position on (log mu, f - budget)
  // with the Illinois halving; every third step is a plain bisection.
  double g_lo = f_lo - budget, g_hi = f_hi - budget;
  int side = 0;
  for (int step = 0; evaluations < s.max_evaluations && hi - lo > s.relative_tolerance * hi;
       ++step) {
    const double a = std::log(lo), b = std::log(hi);
    double t = (step % 3 == 2 || !std::isfinite(g_lo)) ? 0.5 : g_lo / (g_lo - g_hi);
    t = std::fmin(std::fmax(t, 0.01), 0.99);
    const double mid = std::exp(a + t * (b - a));
    const double g_mid = f(mid) - budget;
    ++evaluations;
    if (g_mid > 0) {
      lo = mid;
      g_lo = g_mid;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = mid;
      g_hi = g_mid;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  return hi;
}

}  // namespace isac::beamforming
