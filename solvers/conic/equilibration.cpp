#include "solvers/conic/equilibration.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace isac::conic {

namespace {

constexpr double kMinFactor = 1e-4;
constexpr double kMaxFactor = 1e4;

// First row of each group of rows that must share one factor, plus the end.
std::vector<int> row_groups(const ConeSpec& cone) {
  std::vector<int> starts;
  int row = 0;
  for (int i = 0; i < cone.zero + cone.nonneg; ++i) starts.push_back(row++);
  for (int q : cone.soc) {
    starts.push_back(row);
    row += q;
  }
  for (int n : cone.psd) {
    starts.push_back(row);
    row += static_cast<int>(psd_rows(n));  // a validated cone fits in int
  }
  for (int n : cone.hpsd) {
    starts.push_back(row);
    row += n * n;
  }
  starts.push_back(row);
  return starts;
}

double sqrt_inverse(double norm) {
  if (norm <= 0.0) return 1.0;
  return 1.0 / std::sqrt(norm);
}

}  // namespace

Scaling ruiz_scaling(const SparseMatrix& a, const ConeSpec& cone, int passes) {
  const int m = static_cast<int>(a.rows());
  const int n = static_cast<int>(a.cols());
  Scaling s;
  s.row = Eigen::VectorXd::Ones(m);
  s.col = Eigen::VectorXd::Ones(n);
  const std::vector<int> groups = row_groups(cone);
  Eigen::VectorXd row_norm(m);
  Eigen::VectorXd col_norm(n);
  for (int pass = 0; pass < passes; ++pass) {
    row_norm.setZero();
    col_norm.setZero();
    for (int j = 0; j < n; ++j)
      for (SparseMatrix::InnerIterator it(a, j); it; ++it) {
        const double v = std::abs(it.value() * s.row[it.row()] * s.col[j]);
        row_norm[it.row()] = std::max(row_norm[it.row()], v);
        col_norm[j] = std::max(col_norm[j], v);
      }
    for (std::size_t g = 0; g + 1 < groups.size(); ++g) {
      const int first = groups[g];
      const int count = groups[g + 1] - first;
      const double factor = sqrt_inverse(row_norm.segment(first, count).maxCoeff());
      s.row.segment(first, count) *= factor;
    }
    for (int j = 0; j < n; ++j) s.col[j] *= sqrt_inverse(col_norm[j]);
    s.row = s.row.cwiseMax(kMinFactor).cwiseMin(kMaxFactor);
    s.col = s.col.cwiseMax(kMinFactor).cwiseMin(kMaxFactor);
  }
  return s;
}

SparseMatrix scale_matrix(const SparseMatrix& a, const Scaling& scaling) {
  SparseMatrix scaled = a;
  for (int j = 0; j < scaled.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(scaled, j); it; ++it)
      it.valueRef() *= scaling.row[it.row()] * scaling.col[j];
  return scaled;
}

void choose_vector_scales(const Eigen::VectorXd& b, const Eigen::VectorXd& c, Scaling& scaling) {
  const double b_norm = b.size() ? b.cwiseProduct(scaling.row).lpNorm<Eigen::Infinity>() : 0.0;
  const double c_norm = c.size() ? c.cwiseProduct(scaling.col).lpNorm<Eigen::Infinity>() : 0.0;
  scaling.b_scale = b_norm > 0.0 ? std::clamp(1.0 / b_norm, kMinFactor, kMaxFactor) : 1.0;
  scaling.c_scale = c_norm > 0.0 ? std::clamp(1.0 / c_norm, kMinFactor, kMaxFactor) : 1.0;
}

}  // namespace isac::conic
