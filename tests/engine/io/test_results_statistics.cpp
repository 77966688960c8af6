// Student-t quantiles against published tables, and a confidence interval
// against a hand computation.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/results_statistics.hpp"

using namespace isac::io;

TEST_CASE("t quantiles match the published two-sided 95% table", "[io]") {
  // t_{0.975, dof}: NIST/SEMATECH e-Handbook table 1.3.6.7.2 lists these to
  // three decimals; the digits here are the same values to nine.
  const std::pair<int, double> table[] = {{1, 12.706204736}, {2, 4.302652730},  {3, 3.182446305},
                                          {4, 2.776445105},  {5, 2.570581836},  {9, 2.262157163},
                                          {10, 2.228138852}, {30, 2.042272456}, {100, 1.983971519}};
  for (const auto& [dof, t] : table) {
    INFO("dof " << dof);
    REQUIRE(student_t_quantile(0.975, dof) == Approx(t).epsilon(1e-8));
  }
  // Large dof tends to the normal quantile 1.959963985.
  REQUIRE(student_t_quantile(0.975, 100000) == Approx(1.959963985).epsilon(1e-4));
  REQUIRE(student_t_quantile(0.995, 10) == Approx(3.169272667).epsilon(1e-8));
}

TEST_CASE("t distribution closed forms", "[io]") {
  // dof 1 is Cauchy: P(|T| <= t) = 2 atan(t) / pi; dof 2: t / sqrt(2 + t^2).
  for (double t : {0.1, 1.0, 3.7, 40.0}) {
    REQUIRE(student_t_two_sided(t, 1) == Approx(2.0 * std::atan(t) / M_PI).epsilon(1e-14));
    REQUIRE(student_t_two_sided(t, 2) == Approx(t / std::sqrt(2.0 + t * t)).epsilon(1e-14));
  }
  REQUIRE(student_t_two_sided(0.0, 7) == 0.0);
  REQUIRE(student_t_quantile(0.5, 7) == Approx(0.0).margin(1e-12));
  REQUIRE_THROWS_AS(student_t_quantile(1.0, 3), std::invalid_argument);
  REQUIRE_THROWS_AS(student_t_two_sided(1.0, 0), std::invalid_argument);
}

TEST_CASE("mean and 95% interval of a small sample by hand", "[io]") {
  // {1, 2, 3, 4}: mean 2.5, s^2 = 5/3, half-width = 3.182446305 * sqrt(5/3) / 2.
  const MeanInterval m = mean_interval({1, 2, 3, 4});
  REQUIRE(m.n == 4);
  REQUIRE(m.mean == 2.5);
  REQUIRE(m.half_width == Approx(2.0542603).epsilon(1e-7));

  const MeanInterval one = mean_interval({7.25});
  REQUIRE(one.has_mean());
  REQUIRE_FALSE(one.has_interval());
  REQUIRE(one.mean == 7.25);
  REQUIRE_FALSE(mean_interval({}).has_mean());
  // Identical values: no spread, zero-width interval (never NaN).
  REQUIRE(mean_interval({3, 3, 3}).half_width == 0.0);
}

TEST_CASE("identical values have their exact mean and a zero interval", "[io]") {
  const std::vector<double> same(200, 42847.267875372);
  const isac::io::MeanInterval m = isac::io::mean_interval(same, 0.95);
  CHECK(m.mean == 42847.267875372);
  CHECK(m.half_width == 0.0);
}
