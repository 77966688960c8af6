#pragma once
// Sample statistics for `isac summary`: mean and a Student-t confidence
// interval over the realizations of one (point, algorithm).
#include <cstddef>
#include <vector>

namespace isac::io {

// P(|T| <= t) for T ~ Student t with `dof` >= 1 degrees of freedom, by the
// finite series of Abramowitz & Stegun 26.7.3 (odd dof) and 26.7.4 (even dof).
double student_t_two_sided(double t, int dof);

// The t with P(T <= t) = p, for 0.5 <= p < 1 and dof >= 1 (bisection on the
// series above, to double precision).
double student_t_quantile(double p, int dof);

struct MeanInterval {
  std::size_t n = 0;
  double mean = 0;        // meaningful when n >= 1
  double half_width = 0;  // meaningful when n >= 2: the interval is mean +- half_width
  bool has_mean() const { return n >= 1; }
  bool has_interval() const { return n >= 2; }
};

// Mean of `values` and the half-width of its two-sided `level` confidence
// interval, t_{(1+level)/2, n-1} s / sqrt(n) with s the sample deviation.
MeanInterval mean_interval(const std::vector<double>& values, double level = 0.95);

// As above with a precomputed t quantile (the summary reuses one per n).
MeanInterval mean_interval_with_t(const std::vector<double>& values, double t_quantile);

}  // namespace isac::io
