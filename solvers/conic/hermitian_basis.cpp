#include "solvers/conic/hermitian_basis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "solvers/conic/hermitian_eigen.hpp"
#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

namespace {

// C = A B for n x n complex matrices in split column-major storage, or only
// C's lower triangle (rows j.. of column j) when the product is known to be
// Hermitian. The inner loop runs down a column, so it vectorizes.
void multiply(int n, const double* ar, const double* ai, const double* br, const double* bi,
              double* cr, double* ci, bool lower) {
  for (int j = 0; j < n; ++j) {
    const int first = lower ? j : 0;
    double* cr_j = cr + j * n;
    double* ci_j = ci + j * n;
    for (int i = first; i < n; ++i) cr_j[i] = ci_j[i] = 0.0;
    for (int k = 0; k < n; ++k) {
      const double xr = br[k + j * n], xi = bi[k + j * n];
      const double* ar_k = ar + k * n;
      const double* ai_k = ai + k * n;
      for (int i = first; i < n; ++i) {
        cr_j[i] += ar_k[i] * xr - ai_k[i] * xi;
        ci_j[i] += ar_k[i] * xi + ai_k[i] * xr;
      }
    }
  }
}

// Whether the Hermitian matrix X (full, split storage) is a I.
bool scalar_multiple(const double* xr, const double* xi, int n) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (i == j ? xr[i + i * n] != xr[0] || xi[i + i * n] != 0.0
                 : xr[i + j * n] != 0.0 || xi[i + j * n] != 0.0)
        return false;
  return true;
}

// Whether X = w w^H / d with w = X(:, pivot) and d = X(pivot, pivot), the
// largest diagonal entry in magnitude, to kRankOneTolerance of X's largest
// entry (data rounded once, as h h^H, pass; a generic matrix fails at its
// first entries).
bool rank_one(const double* xr, const double* xi, int n, int& pivot) {
  constexpr double kRankOneTolerance = 1e-14;
  pivot = 0;
  double largest = 0.0;
  for (int j = 0; j < n * n; ++j) largest = std::max(largest, std::abs(xr[j]) + std::abs(xi[j]));
  for (int j = 1; j < n; ++j)
    if (std::abs(xr[j + j * n]) > std::abs(xr[pivot + pivot * n])) pivot = j;
  const double d = xr[pivot + pivot * n];
  if (d == 0.0) return false;
  const double tolerance = kRankOneTolerance * largest;
  const double* wr = xr + pivot * n;
  const double* wi = xi + pivot * n;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      const double pr = (wr[i] * wr[j] + wi[i] * wi[j]) / d;  // w_i conj(w_j) / d
      const double pi = (wi[i] * wr[j] - wr[i] * wi[j]) / d;
      if (std::abs(xr[i + j * n] - pr) > tolerance || std::abs(xi[i + j * n] - pi) > tolerance)
        return false;
    }
  return true;
}

}  // namespace

template <class Entry>
void HermitianBasis::set(int n, const Entry& entry) {
  n_ = n;
  const std::size_t size = static_cast<std::size_t>(n) * n;
  v_re_.resize(size);
  v_im_.resize(size);
  vh_re_.resize(size);
  vh_im_.resize(size);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      const std::complex<double> v = entry(i, k);
      v_re_[i + k * n] = v.real();
      v_im_[i + k * n] = v.imag();
      vh_re_[k + i * n] = v.real();
      vh_im_[k + i * n] = -v.imag();
    }
}

void HermitianBasis::assign(const SmallHermitianEigen& eig) {
  set(eig.order(),
      [&](int i, int k) { return std::complex<double>(eig.vector_re(i, k), eig.vector_im(i, k)); });
}

void HermitianBasis::assign(const Eigen::MatrixXcd& vectors) {
  set(static_cast<int>(vectors.rows()), [&](int i, int k) { return vectors(i, k); });
}

void HermitianBasis::change(const Eigen::Ref<const Eigen::VectorXd>& in,
                            Eigen::Ref<Eigen::VectorXd> out, bool into) const {
  const int n = n_;
  const std::size_t size = static_cast<std::size_t>(n) * n;
  x_re_.resize(size);
  x_im_.resize(size);
  w_re_.resize(size);
  w_im_.resize(size);
  double* xr = x_re_.data();
  double* xi = x_im_.data();
  int row = 0;
  for (int j = 0; j < n; ++j) {
    xr[j + j * n] = in[row++];
    xi[j + j * n] = 0.0;
    for (int i = j + 1; i < n; ++i, row += 2) {
      const double re = in[row] / kSqrt2, im = in[row + 1] / kSqrt2;
      xr[i + j * n] = re;
      xi[i + j * n] = im;
      xr[j + i * n] = re;
      xi[j + i * n] = -im;
    }
  }
  // Into the eigenbasis V^H X V, back V X V^H: L X L^H either way.
  const double* lr = into ? vh_re_.data() : v_re_.data();
  const double* li = into ? vh_im_.data() : v_im_.data();
  const double* rr = into ? v_re_.data() : vh_re_.data();
  const double* ri = into ? v_im_.data() : vh_im_.data();
  // Constraint matrices are often a multiple of the identity (a trace) or of
  // rank one (a channel's h h^H): L (a I) L^H = a I, and L w w^H L^H / d is
  // an outer product, for a fraction of the two matrix products.
  if (scalar_multiple(xr, xi, n)) {
    if (out.data() != in.data()) out = in;
    return;
  }
  int pivot = 0;
  if (rank_one(xr, xi, n, pivot)) {
    double* yr = w_re_.data();
    double* yi = w_im_.data();
    for (int i = 0; i < n; ++i) yr[i] = yi[i] = 0.0;
    for (int k = 0; k < n; ++k) {  // y = L w, w = X(:, pivot)
      const double wr = xr[k + pivot * n], wi = xi[k + pivot * n];
      for (int i = 0; i < n; ++i) {
        yr[i] += lr[i + k * n] * wr - li[i + k * n] * wi;
        yi[i] += lr[i + k * n] * wi + li[i + k * n] * wr;
      }
    }
    const double inv_d = 1.0 / xr[pivot + pivot * n];
    row = 0;
    for (int j = 0; j < n; ++j) {  // y y^H / d
      out[row++] = inv_d * (yr[j] * yr[j] + yi[j] * yi[j]);
      for (int i = j + 1; i < n; ++i, row += 2) {
        out[row] = kSqrt2 * inv_d * (yr[i] * yr[j] + yi[i] * yi[j]);
        out[row + 1] = kSqrt2 * inv_d * (yi[i] * yr[j] - yr[i] * yi[j]);
      }
    }
    return;
  }
  multiply(n, lr, li, xr, xi, w_re_.data(), w_im_.data(), false);
  multiply(n, w_re_.data(), w_im_.data(), rr, ri, xr, xi, true);
  row = 0;
  for (int j = 0; j < n; ++j) {
    out[row++] = xr[j + j * n];
    for (int i = j + 1; i < n; ++i, row += 2) {
      out[row] = kSqrt2 * xr[i + j * n];
      out[row + 1] = kSqrt2 * xi[i + j * n];
    }
  }
}

}  // namespace isac::conic
