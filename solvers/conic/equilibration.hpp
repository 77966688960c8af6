#pragma once
// Ruiz equilibration: A -> D A E with D constant on every cone block (so the
// cone is unchanged), then b and c scaled to unit size. With the scaled
// solution (xh, yh, sh), the original one is x = E xh / sb, s = D^-1 sh / sb,
// y = D yh / sc.
#include <Eigen/Core>

#include "solvers/conic/problem.hpp"

namespace isac::conic {

struct Scaling {
  Eigen::VectorXd row;  // D
  Eigen::VectorXd col;  // E
  double b_scale = 1.0;
  double c_scale = 1.0;
};

// The row and column factors of `passes` Ruiz sweeps over A (identity for 0).
Scaling ruiz_scaling(const SparseMatrix& a, const ConeSpec& cone, int passes);
// D A E.
SparseMatrix scale_matrix(const SparseMatrix& a, const Scaling& scaling);
// Chooses b_scale and c_scale so that the scaled b and c have unit inf-norm.
void choose_vector_scales(const Eigen::VectorXd& b, const Eigen::VectorXd& c, Scaling& scaling);

}  // namespace isac::conic
