#pragma once
// Rank-one extraction from a relaxed covariance (docs/model.md §6.5): the
// principal eigenvector scaled to sqrt(lambda1), and lambda2/lambda1 as the
// measure of how far the relaxation was from rank one.
#include "engine/model/complex_types.hpp"

namespace isac::beamforming {

struct RankOne {
  model::CVector vector;  // sqrt(lambda1) u1 (zero when lambda1 <= 0)
  double ratio = 0;       // lambda2 / lambda1 (0 for a zero or 1 x 1 matrix)
};

RankOne rank_one(const model::CMatrix& covariance);

}  // namespace isac::beamforming
