#pragma once
// Probabilistic LoS channel of docs/model.md §2.
#include "engine/model/complex_types.hpp"
#include "engine/model/geometry.hpp"

namespace isac::model {

struct LosConstants {
  double c = 11.95;
  double d = 0.136;
};

// P_LoS with the elevation given in radians (converted to degrees inside, as
// the paper's constants expect).
double los_probability(double elevation, const LosConstants& k);
// d P_LoS / d theta (per radian) = P (1 - P) D 180/pi.
double los_probability_derivative(double elevation, const LosConstants& k);

// a(theta)_m = exp(-j pi m sin theta), m = 0..M-1 (half-wavelength ULA).
CVector steering_vector(double elevation, int antennas);
// d a / d theta: -j pi m cos(theta) a_m.
CVector steering_vector_derivative(double elevation, int antennas);

// h = sqrt(alpha0 / d^2) (sqrt(P_LoS) a(theta) + sqrt(P_NLoS) h~).
CVector user_channel(const LinkGeometry& link, const CVector& nlos, double alpha0,
                     const LosConstants& k);
// The same, written into `out` (e.g. a column of a matrix) without allocating.
void user_channel_into(const LinkGeometry& link, Eigen::Ref<const CVector> nlos, double alpha0,
                       const LosConstants& k, Eigen::Ref<CVector> out);

}  // namespace isac::model
