#pragma once
// The Schur complement of the HKM interior-point direction,
//   M_ij = sum over blocks of tr(F_i X F_j Z^-1),
// formed block by block from the sparse F_i: for each F_j either through
// the dense product X F_j Z^-1 (restricted to the rows F_j touches) or,
// when F_j and the F_i before it have few entries, straight from the
// entries, whichever costs fewer operations. The SDPLIB problems range
// from one entry per F_i (max-cut) to nearly dense blocks (control), so
// neither rule alone is cheap for both.
#include <Eigen/Core>

#include "solvers/conic/sdpa_operator.hpp"

namespace isac::conic {

// x and z_inverse in the layout of SdpaOperator; the result is symmetric
// positive definite when x and z are positive definite and the F_i are
// linearly independent.
Eigen::MatrixXd schur_complement(const SdpaOperator& op, const BlockMatrices& x,
                                 const BlockMatrices& z_inverse);

}  // namespace isac::conic
