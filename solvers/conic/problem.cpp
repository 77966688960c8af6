#include "solvers/conic/problem.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace isac::conic {

namespace {

bool all_finite(const double* values, Eigen::Index count) {
  for (Eigen::Index i = 0; i < count; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

}  // namespace

void ConicProblem::validate() const {
  cone.validate();
  if (a.rows() != cone.dim())
    throw std::invalid_argument("problem.a has " + std::to_string(a.rows()) +
                                " rows but the cone has dimension " + std::to_string(cone.dim()));
  if (b.size() != a.rows())
    throw std::invalid_argument("problem.b has size " + std::to_string(b.size()) + ", expected " +
                                std::to_string(a.rows()));
  if (c.size() != a.cols())
    throw std::invalid_argument("problem.c has size " + std::to_string(c.size()) + ", expected " +
                                std::to_string(a.cols()));
  if (a.cols() == 0) throw std::invalid_argument("problem.a has no columns");
  if (!a.isCompressed()) throw std::invalid_argument("problem.a must be compressed");
  if (!all_finite(a.valuePtr(), a.nonZeros()))
    throw std::invalid_argument("problem.a has a non-finite entry");
  if (!all_finite(b.data(), b.size()))
    throw std::invalid_argument("problem.b has a non-finite entry");
  if (!all_finite(c.data(), c.size()))
    throw std::invalid_argument("problem.c has a non-finite entry");
}

}  // namespace isac::conic
