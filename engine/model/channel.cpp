#include "engine/model/channel.hpp"

#include <cmath>
#include <numbers>

namespace isac::model {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

double los_probability(double elevation, const LosConstants& k) {
  return 1.0 / (1.0 + k.c * std::exp(-k.d * (kDegPerRad * elevation - k.c)));
}

double los_probability_derivative(double elevation, const LosConstants& k) {
  const double p = los_probability(elevation, k);
  return p * (1.0 - p) * k.d * kDegPerRad;
}

CVector steering_vector(double elevation, int antennas) {
  CVector a(antennas);
  // Powers of one phasor instead of one sincos per antenna; the rounding this
  // accumulates over M <= 64 antennas stays near 1e-14.
  const cdouble step = std::polar(1.0, -std::numbers::pi * std::sin(elevation));
  cdouble x = 1.0;
  for (int m = 0; m < antennas; ++m, x *= step) a[m] = x;
  return a;
}

CVector steering_vector_derivative(double elevation, int antennas) {
  CVector a = steering_vector(elevation, antennas);
  const double c = std::numbers::pi * std::cos(elevation);
  for (int m = 0; m < antennas; ++m) a[m] *= cdouble(0.0, -c * m);
  return a;
}

CVector user_channel(const LinkGeometry& link, const CVector& nlos, double alpha0,
                     const LosConstants& k) {
  CVector h(nlos.size());
  user_channel_into(link, nlos, alpha0, k, h);
  return h;
}

void user_channel_into(const LinkGeometry& link, Eigen::Ref<const CVector> nlos, double alpha0,
                       const LosConstants& k, Eigen::Ref<CVector> out) {
  const double p = los_probability(link.elevation, k);
  const double scale = std::sqrt(alpha0) / link.distance;
  const double los = scale * std::sqrt(p), scatter = scale * std::sqrt(1.0 - p);
  const cdouble step = std::polar(1.0, -std::numbers::pi * std::sin(link.elevation));
  cdouble a = 1.0;
  for (Eigen::Index m = 0; m < nlos.size(); ++m, a *= step) out[m] = los * a + scatter * nlos[m];
}

}  // namespace isac::model
