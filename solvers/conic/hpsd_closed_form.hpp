#pragma once
// Closed-form projections of Hermitian blocks of order 2 and 3 onto the PSD
// cone, in the packed layout of cones.hpp. The beamforming problems solve
// hundreds of programs with a dozen 3x3 blocks each, where Eigen's iterative
// eigen solver would take a third of the solver's time.
#include <Eigen/Core>

namespace isac::conic {

// The projection of the 2x2 matrix [[a, conj b], [b, c]] (b real or complex)
// onto the PSD cone is factor * (X - shift I): with eigenvalues lo < 0 < hi,
// X - lo I = (hi - lo) v v^H, so factor = hi / (hi - lo) and shift = lo;
// (1, 0) when X is PSD, (0, 0) when it projects to zero.
struct Psd2Projection {
  double factor = 1.0;
  double shift = 0.0;
};
Psd2Projection psd2_projection(double a, double b_abs, double c);

// Always succeeds: the eigenvalues of a 2x2 Hermitian matrix are exact to
// rounding, and the projection is (hi / (hi - lo)) (X - lo I) when lo < 0 < hi.
void project_hpsd2_closed(Eigen::Ref<Eigen::VectorXd> z);

// Eigenvalues from the characteristic cubic (trigonometric method) and one
// eigenvector only: that of the eigenvalue whose sign the other two do not
// share. Returns false, leaving z untouched, when the cubic cannot certify
// the sign of every eigenvalue (one of them within its error bound of zero)
// or bound the result's error by 1e-11 ||X||; the caller then uses a
// general eigen solver.
bool project_hpsd3_closed(Eigen::Ref<Eigen::VectorXd> z);

}  // namespace isac::conic
