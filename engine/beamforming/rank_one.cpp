#include "engine/beamforming/rank_one.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace isac::beamforming {

RankOne rank_one(const model::CMatrix& covariance) {
  const Eigen::Index n = covariance.rows();
  RankOne out;
  out.vector = model::CVector::Zero(n);
  if (n == 0) return out;
  const Eigen::SelfAdjointEigenSolver<model::CMatrix> eig(covariance);
  const double top = eig.eigenvalues()[n - 1];
  if (!(top > 0)) return out;
  out.vector = std::sqrt(top) * eig.eigenvectors().col(n - 1);
  if (n > 1) out.ratio = std::max(0.0, eig.eigenvalues()[n - 2]) / top;
  return out;
}

}  // namespace isac::beamforming
