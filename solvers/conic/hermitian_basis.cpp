#include "solvers/conic/hermitian_basis.hpp"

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

}  // namespace

void HermitianBasis::assign(const SmallHermitianEigen& eig) {
  n_ = eig.order();
  const std::size_t size = static_cast<std::size_t>(n_) * n_;
  v_re_.resize(size);
  v_im_.resize(size);
  vh_re_.resize(size);
  vh_im_.resize(size);
  for (int k = 0; k < n_; ++k)
    for (int i = 0; i < n_; ++i) {
      const double re = eig.vector_re(i, k), im = eig.vector_im(i, k);
      v_re_[i + k * n_] = re;
      v_im_[i + k * n_] = im;
      vh_re_[k + i * n_] = re;
      vh_im_[k + i * n_] = -im;
    }
}

void HermitianBasis::assign(const Eigen::MatrixXcd& vectors) {
  n_ = static_cast<int>(vectors.rows());
  const std::size_t size = static_cast<std::size_t>(n_) * n_;
  v_re_.resize(size);
  v_im_.resize(size);
  vh_re_.resize(size);
  vh_im_.resize(size);
  for (int k = 0; k < n_; ++k)
    for (int i = 0; i < n_; ++i) {
      v_re_[i + k * n_] = vectors(i, k).real();
      v_im_[i + k * n_] = vectors(i, k).imag();
      vh_re_[k + i * n_] = vectors(i, k).real();
      vh_im_[k + i * n_] = -vectors(i, k).imag();
    }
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
  // Into the eigenbasis V^H X V, back V X V^H.
  const double* lr = into ? vh_re_.data() : v_re_.data();
  const double* li = into ? vh_im_.data() : v_im_.data();
  const double* rr = into ? v_re_.data() : vh_re_.data();
  const double* ri = into ? v_im_.data() : vh_im_.data();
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
