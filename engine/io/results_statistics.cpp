#include "engine/io/results_statistics.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

namespace isac::io {

double student_t_two_sided(double t, int dof) {
  if (dof < 1) throw std::invalid_argument("Student t needs dof >= 1, got " + std::to_string(dof));
  t = std::fabs(t);
  if (std::isinf(t)) return 1.0;
  const double theta = std::atan(t / std::sqrt(static_cast<double>(dof)));
  const double c2 = std::cos(theta) * std::cos(theta);
  if (dof % 2 == 0) {
    // sin(theta) [1 + 1/2 c^2 + 1*3/(2*4) c^4 + ... up to c^(dof-2)]
    double term = 1.0, sum = 1.0;
    for (int k = 1; k <= (dof - 2) / 2; ++k) {
      term *= (2.0 * k - 1.0) / (2.0 * k) * c2;
      sum += term;
    }
    return std::sin(theta) * sum;
  }
  if (dof == 1) return 2.0 * theta / std::numbers::pi;
  // (2/pi) (theta + sin cos [1 + 2/3 c^2 + 2*4/(3*5) c^4 + ... up to c^(dof-3)])
  double term = 1.0, sum = 1.0;
  for (int k = 1; k <= (dof - 3) / 2; ++k) {
    term *= (2.0 * k) / (2.0 * k + 1.0) * c2;
    sum += term;
  }
  return 2.0 / std::numbers::pi * (theta + std::sin(theta) * std::cos(theta) * sum);
}

double student_t_quantile(double p, int dof) {
  if (!(p >= 0.5 && p < 1.0)) {
    throw std::invalid_argument("Student t quantile needs 0.5 <= p < 1, got " + std::to_string(p));
  }
  const double target = 2.0 * p - 1.0;  // P(|T| <= t)
  double lo = 0.0, hi = 1.0;
  while (student_t_two_sided(hi, dof) < target) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_two_sided(mid, dof) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

MeanInterval mean_interval_with_t(const std::vector<double>& values, double t_quantile) {
  MeanInterval out;
  out.n = values.size();
  if (out.n == 0) return out;
  // Sums of deviations from the first value: identical values (e.g. the
  // energy of a fixed trajectory) then give exactly their value and a zero
  // interval instead of rounding noise, and large offsets lose no digits.
  const double shift = values.front();
  double sum = 0;
  for (double v : values) sum += v - shift;
  const double mean_shifted = sum / static_cast<double>(out.n);
  out.mean = shift + mean_shifted;
  if (out.n < 2) return out;
  double squares = 0;
  for (double v : values) squares += (v - shift - mean_shifted) * (v - shift - mean_shifted);
  const double n = static_cast<double>(out.n);
  out.half_width = t_quantile * std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  return out;
}

MeanInterval mean_interval(const std::vector<double>& values, double level) {
  if (values.size() < 2) return mean_interval_with_t(values, 0.0);
  const double t = student_t_quantile(0.5 * (1.0 + level), static_cast<int>(values.size()) - 1);
  return mean_interval_with_t(values, t);
}

}  // namespace isac::io
