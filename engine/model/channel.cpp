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
  const double phase = std::numbers::pi * std::sin(elevation);
  for (int m = 0; m < antennas; ++m) a[m] = std::polar(1.0, -phase * m);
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
  const double p = los_probability(link.elevation, k);
  const double scale = std::sqrt(alpha0) / link.distance;
  const int antennas = static_cast<int>(nlos.size());
  return scale *
         (std::sqrt(p) * steering_vector(link.elevation, antennas) + std::sqrt(1.0 - p) * nlos);
}

}  // namespace isac::model
