#include "solvers/conic/anderson.hpp"

#include <algorithm>
#include <cmath>

namespace isac::conic {

AndersonAccelerator::AndersonAccelerator(int dim, int memory, double regularization, int type)
    : memory_(memory),
      type_(type),
      regularization_(regularization),
      prev_f_(dim),
      prev_g_(dim),
      g_(dim),
      delta_f_(dim, memory),
      delta_g_(dim, memory),
      delta_x_(dim, type == 1 ? memory : 0),
      gram_(memory, memory) {}

void AndersonAccelerator::reset() {
  count_ = 0;
  has_previous_ = false;
}

bool AndersonAccelerator::step(const Eigen::VectorXd& x, const Eigen::VectorXd& fx,
                               Eigen::VectorXd& next) {
  g_ = x - fx;
  if (memory_ == 0) {
    next = fx;
    return false;
  }
  if (has_previous_) {
    const int col = count_ % memory_;
    delta_f_.col(col) = fx - prev_f_;
    delta_g_.col(col) = g_ - prev_g_;
    if (type_ == 1) delta_x_.col(col) = delta_f_.col(col) + delta_g_.col(col);
    ++count_;
    const int used = std::min(count_, memory_);
    const Eigen::MatrixXd& l = left();
    // The new column and row of L'Y as matrix-vector products (one pass
    // over the history instead of 2 * used dot products); for type II the
    // matrix is Y'Y, symmetric, and the row is the column.
    gram_.col(col).head(used).noalias() = l.leftCols(used).transpose() * delta_g_.col(col);
    if (type_ == 1)
      gram_.row(col).head(used).noalias() =
          (delta_g_.leftCols(used).transpose() * l.col(col)).transpose();
    else
      gram_.row(col).head(used) = gram_.col(col).head(used).transpose();
  }
  prev_f_ = fx;
  prev_g_ = g_;
  has_previous_ = true;
  const int used = std::min(count_, memory_);
  if (used == 0) {
    next = fx;
    return false;
  }
  system_ = gram_.topLeftCorner(used, used);
  const double trace = system_.trace();
  if (trace == 0.0 || !std::isfinite(trace)) {
    next = fx;
    return false;
  }
  system_.diagonal().array() += regularization_ * std::abs(trace);
  rhs_.noalias() = left().leftCols(used).transpose() * g_;
  if (type_ == 1) {
    lu_.compute(system_);
    gamma_ = lu_.solve(rhs_);
  } else {
    ldlt_.compute(system_);
    if (ldlt_.info() != Eigen::Success) {
      next = fx;
      return false;
    }
    gamma_ = ldlt_.solve(rhs_);
  }
  if (!gamma_.allFinite()) {
    next = fx;
    return false;
  }
  next = fx;
  next.noalias() -= delta_f_.leftCols(used) * gamma_;
  return true;
}

}  // namespace isac::conic
