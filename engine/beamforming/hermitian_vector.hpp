#pragma once
// The row layout of the conic solver's Hermitian PSD block (docs/solver.md):
// per column j the real diagonal entry, then sqrt(2) Re and sqrt(2) Im of
// each entry (i, j) below it. Its Euclidean inner product is Re tr(X Y), so a
// linear functional tr(H G) of a Hermitian variable G is the dot product of
// hvec(H) with G's rows.
#include <Eigen/Core>

#include "engine/model/complex_types.hpp"

namespace isac::beamforming {

inline int hvec_size(int n) {
  return n * n;
}

// Writes the n^2 rows of the Hermitian matrix a into out.
void hvec_into(const model::CMatrix& a, Eigen::Ref<Eigen::VectorXd> out);
Eigen::VectorXd hvec(const model::CMatrix& a);
// The inverse: the Hermitian n x n matrix of n^2 rows.
model::CMatrix hmat(const Eigen::Ref<const Eigen::VectorXd>& rows, int n);

}  // namespace isac::beamforming
