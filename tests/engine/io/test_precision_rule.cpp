// The stopping rule of precision-driven sweeps against the summary's own
// statistics (mean_interval): a point stops at the first whole batch where
// every algorithm's 95 % half-width is within ci_rel of its mean.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/io/precision_rule.hpp"
#include "engine/io/results_statistics.hpp"

using namespace isac;
using namespace isac::io;

namespace {

std::size_t job_of(const PrecisionGrid& g, std::size_t p, int r, std::size_t a) {
  return (p * static_cast<std::size_t>(g.realizations) + static_cast<std::size_t>(r)) *
             g.algorithms +
         a;
}

// The first n (min, min + batch, ..., max) at which every algorithm's
// interval over the first n values meets the target, by the summary's
// two-pass statistics; max if none does.
int expected_stop(const PrecisionGrid& g, const std::vector<std::vector<double>>& by_algorithm) {
  for (int n = g.target.min;; n = std::min(n + g.target.batch, g.realizations)) {
    bool all = true;
    for (const auto& values : by_algorithm) {
      const MeanInterval m = mean_interval(std::vector<double>(values.begin(), values.begin() + n));
      all = all && m.half_width <= g.target.ci_rel * std::abs(m.mean);
    }
    if (all || n == g.realizations) return n;
  }
}

}  // namespace

TEST_CASE("the rule stops each point at the first batch that meets its target", "[precision]") {
  PrecisionGrid g;
  g.target = {4, 40, 3, 0.05};
  g.points = 3;
  g.realizations = 40;
  g.algorithms = 2;
  const std::size_t jobs = g.points * 40 * 2;
  std::vector<double> rate(jobs);
  std::vector<std::vector<std::vector<double>>> values(g.points,
                                                       std::vector<std::vector<double>>(2));
  // Point 0: almost constant (stops at min); 1: noisy (stops later); 2: a
  // sign-alternating mean near zero (never precise: runs to max).
  for (std::size_t p = 0; p < g.points; ++p)
    for (int r = 0; r < 40; ++r)
      for (std::size_t a = 0; a < 2; ++a) {
        const double wobble = std::sin(1.7 * r + 0.3 * static_cast<double>(a) + 1.1 * p);
        const double v = p == 0 ? 100 + 0.01 * wobble : p == 1 ? 100 + 15 * wobble : wobble;
        rate[job_of(g, p, r, a)] = v;
        values[p][a].push_back(v);
      }

  const std::vector<std::uint8_t> all_done(jobs, 1);
  for (std::size_t p = 0; p < g.points; ++p) {
    const PointPrecision s = point_precision(g, p, all_done, rate);
    INFO("point " << p);
    CHECK(s.settled);
    CHECK(s.needed == expected_stop(g, values[p]));
  }
  CHECK(point_precision(g, 0, all_done, rate).needed == 4);
  CHECK(point_precision(g, 0, all_done, rate).met);
  const PointPrecision noisy = point_precision(g, 1, all_done, rate);
  CHECK(noisy.needed > 4);
  CHECK(noisy.needed < 40);
  CHECK(noisy.met);
  CHECK(point_precision(g, 2, all_done, rate).needed == 40);
  CHECK_FALSE(point_precision(g, 2, all_done, rate).met);

  // Replayed from scratch, round by round, the rule asks for exactly those jobs.
  std::vector<std::uint8_t> done(jobs, 0);
  int rounds = 0;
  for (;; ++rounds) {
    const std::vector<bool> skip = precision_round_skip(g, done, rate);
    bool any = false;
    for (std::size_t j = 0; j < jobs; ++j)
      if (!skip[j]) {
        CHECK(done[j] == 0);
        done[j] = 1;
        any = true;
      }
    if (!any) break;
  }
  CHECK(rounds == (40 - 4) / 3 + 1);  // point 2's batches: 4, 7, ..., 37, 40
  for (std::size_t p = 0; p < g.points; ++p)
    for (int r = 0; r < 40; ++r)
      CHECK(done[job_of(g, p, r, 0)] == (r < point_precision(g, p, all_done, rate).needed));

  // A batch with a job missing is never judged: the point waits for it.
  std::vector<std::uint8_t> partial = all_done;
  partial[job_of(g, 1, 2, 1)] = 0;
  const PointPrecision waiting = point_precision(g, 1, partial, rate);
  CHECK_FALSE(waiting.settled);
  CHECK(waiting.needed == 4);
}
