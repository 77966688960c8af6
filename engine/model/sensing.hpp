#pragma once
// Echo model and Cramer-Rao bound of the elevation angle (docs/model.md §4).
#include "engine/model/channel.hpp"

namespace isac::model {

// A(theta) = sqrt(P_LoS) a a^H + sqrt(kappa P_NLoS) Phi.
CMatrix echo_response(double elevation, const CMatrix& phi, double kappa, const LosConstants& k);
// dA/dtheta with Phi held fixed. The derivatives of sqrt(P_LoS) and
// sqrt(kappa P_NLoS) are written without dividing by sqrt(P) or sqrt(1 - P),
// so they stay finite as P_LoS -> 1 near theta = pi/2.
CMatrix echo_derivative(double elevation, const CMatrix& phi, double kappa, const LosConstants& k);

// beta = sigma_rcs / (2 d) (no alpha0 factor, as the paper writes it).
double reflection_coefficient(double rcs, double distance);

// What the CRB of one target in one slot depends on besides its covariance:
// CRB = noise / (2 beta^2 tr(Q I)) with Q = dA^H dA (Hermitian PSD).
struct TargetSensing {
  CMatrix fisher_gain;  // Q
  double beta = 0;
  double elevation = 0;  // theta of the target seen from its UAV (rad)
};

TargetSensing target_sensing(const LinkGeometry& link, const CMatrix& phi, double rcs, double kappa,
                             const LosConstants& k);

// +infinity when tr(Q I) <= 0 (no sensing power towards the target).
double crb(const TargetSensing& t, const CMatrix& covariance, double noise_power);

// The right side of (8b) as a linear constraint: tr(Q I) >= noise / (2 Gamma beta^2).
double required_fisher_trace(const TargetSensing& t, double noise_power, double threshold);

// The least sensing power meeting the CRB: the required Fisher trace over
// the largest eigenvalue of Q (a rank-one beam along its eigenvector);
// +infinity when Q = 0.
double least_sensing_power(const TargetSensing& t, double noise_power, double threshold);

}  // namespace isac::model
