#include "engine/io/precision_rule.hpp"

#include <algorithm>
#include <cmath>

#include "engine/io/results_statistics.hpp"

namespace isac::io {

namespace {

std::size_t job_of(const PrecisionGrid& g, std::size_t point, int realization,
                   std::size_t algorithm) {
  return (point * static_cast<std::size_t>(g.realizations) +
          static_cast<std::size_t>(realization)) *
             g.algorithms +
         algorithm;
}

// Running mean and sum of squared deviations (Welford), per algorithm, over
// the realizations taken in order: each batch adds to them instead of
// recomputing from the first realization.
struct Running {
  int n = 0;
  double mean = 0, m2 = 0;
  void add(double x) {
    ++n;
    const double d = x - mean;
    mean += d / n;
    m2 += d * (x - mean);
  }
};

// Whether every algorithm's mean is as precise as the target asks.
bool precise_enough(const PrecisionGrid& g, const std::vector<Running>& runs) {
  const int n = runs.empty() ? 0 : runs[0].n;
  if (n < 2) return false;
  const double t = student_t_quantile(0.975, n - 1);
  for (const Running& r : runs) {
    const double half_width = t * std::sqrt(r.m2 / (n - 1) / n);
    if (!(half_width <= g.target.ci_rel * std::abs(r.mean))) return false;
  }
  return true;
}

}  // namespace

PointPrecision point_precision(const PrecisionGrid& g, std::size_t point,
                               const std::vector<std::uint8_t>& done,
                               const std::vector<double>& sum_rate) {
  PointPrecision p;
  std::vector<Running> runs(g.algorithms);
  int counted = 0;  // realizations added to `runs`
  p.needed = std::min(g.target.min, g.realizations);
  for (;;) {
    for (int r = counted; r < p.needed; ++r)
      for (std::size_t a = 0; a < g.algorithms; ++a)
        if (done[job_of(g, point, r, a)] == 0) return p;  // this batch is still running
    for (; counted < p.needed; ++counted)
      for (std::size_t a = 0; a < g.algorithms; ++a)
        runs[a].add(sum_rate[job_of(g, point, counted, a)]);
    p.met = precise_enough(g, runs);
    if (p.met || p.needed >= g.realizations) {
      p.settled = true;
      return p;
    }
    p.needed = std::min(p.needed + g.target.batch, g.realizations);
  }
}

std::vector<bool> precision_round_skip(const PrecisionGrid& g,
                                       const std::vector<std::uint8_t>& done,
                                       const std::vector<double>& sum_rate) {
  std::vector<bool> skip(done.size(), true);
  for (std::size_t point = 0; point < g.points; ++point) {
    const PointPrecision p = point_precision(g, point, done, sum_rate);
    if (p.settled) continue;
    for (int r = 0; r < p.needed; ++r)
      for (std::size_t a = 0; a < g.algorithms; ++a) {
        const std::size_t j = job_of(g, point, r, a);
        skip[j] = done[j] != 0;
      }
  }
  return skip;
}

}  // namespace isac::io
