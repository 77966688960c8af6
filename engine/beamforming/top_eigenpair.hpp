#pragma once
// The largest eigenvalue of a 3 x 3 Hermitian matrix and a unit eigenvector
// of it, in closed form: the sensing step's multiplier search needs only
// that pair of one small matrix per target and trial, where a full
// iterative decomposition was most of a beamforming's time.
#include <Eigen/Core>

namespace isac::beamforming {

struct TopEigenpair {
  double value = 0;
  Eigen::Vector3cd vector = Eigen::Vector3cd::Zero();
};

// Eigenvalues from the characteristic cubic (trigonometric method), the
// eigenvector as the longest cross product of two rows of A - lambda I.
// Returns false, for the caller to use a general solver, when the largest
// eigenvalue is not separated from the next by 10^-6 of the spectrum's
// spread (the eigenvector is then ill-determined) or the cross products
// have cancelled.
bool top_eigenpair3(const Eigen::Matrix3cd& a, TopEigenpair& out);

}  // namespace isac::beamforming
