#include "solvers/conic/hermitian_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// The matrix is scaled to a largest entry of 1, so subdiagonal entries below
// this are far under rounding of its norm: dropping them cannot change the
// result, and keeping them would let squares underflow in the rotations.
constexpr double kNegligible = 1e-150;

}  // namespace

bool SmallHermitianEigen::compute(const Eigen::Ref<const Eigen::VectorXd>& z, int n) {
  n_ = n;
  // Unpack, scaled to a largest entry of 1 so that no square can overflow.
  double largest = 0.0;
  for (Eigen::Index k = 0; k < z.size(); ++k) largest = std::max(largest, std::abs(z[k]));
  scale_ = largest > 0.0 ? largest : 1.0;
  const double inv = 1.0 / scale_;
  int k = 0;
  for (int j = 0; j < n; ++j) {
    re_[j + j * n] = inv * z[k++];
    im_[j + j * n] = 0.0;
    for (int i = j + 1; i < n; ++i, k += 2) {
      const double r = inv * z[k] / kSqrt2, m = inv * z[k + 1] / kSqrt2;
      re_[i + j * n] = r;
      im_[i + j * n] = m;
      re_[j + i * n] = r;
      im_[j + i * n] = -m;
    }
  }
  tridiagonalize();
  accumulate_reflections();
  if (!diagonalize()) return false;
  sort_and_form_vectors();
  return true;
}

// Q^H A Q = T with Q = H_0 ... H_{n-2}, H_k = I - tau_k v_k v_k^H chosen so
// that H_k^H maps column k below the diagonal onto a real multiple of its
// first unit vector (LAPACK's zlarfg convention); T is real.
void SmallHermitianEigen::tridiagonalize() {
  const int n = n_;
  double pre[kMaxOrder], pim[kMaxOrder];
  for (int k = 0; k + 1 < n; ++k) {
    const int first = k + 1;
    double* vre = hre_ + k * n;
    double* vim = him_ + k * n;
    const double ar = re_[first + k * n], ai = im_[first + k * n];
    double tail = 0.0;
    for (int i = first + 1; i < n; ++i)
      tail += re_[i + k * n] * re_[i + k * n] + im_[i + k * n] * im_[i + k * n];
    if (tail == 0.0 && ai == 0.0) {
      tau_re_[k] = tau_im_[k] = 0.0;
      sub_[k] = ar;
      continue;
    }
    const double beta = -std::copysign(std::sqrt(ar * ar + ai * ai + tail), ar);
    tau_re_[k] = (beta - ar) / beta;
    tau_im_[k] = -ai / beta;
    sub_[k] = beta;
    // v = (1, x_tail / (alpha - beta)).
    const double dr = ar - beta, di = ai;
    const double dd = dr * dr + di * di;
    const double qr = dr / dd, qi = -di / dd;
    vre[first] = 1.0;
    vim[first] = 0.0;
    for (int i = first + 1; i < n; ++i) {
      const double xr = re_[i + k * n], xi = im_[i + k * n];
      vre[i] = xr * qr - xi * qi;
      vim[i] = xr * qi + xi * qr;
    }
    // A22 <- H^H A22 H = A22 - v w^H - w v^H, w = tau p - |tau|^2 (v^H p) / 2 v,
    // p = A22 v.
    double gamma = 0.0;
    for (int i = first; i < n; ++i) {
      double sr = 0.0, si = 0.0;
      for (int j = first; j < n; ++j) {
        const double mr = re_[i + j * n], mi = im_[i + j * n];
        sr += mr * vre[j] - mi * vim[j];
        si += mr * vim[j] + mi * vre[j];
      }
      pre[i] = sr;
      pim[i] = si;
      gamma += vre[i] * sr + vim[i] * si;  // Re(conj(v_i) p_i)
    }
    const double tr = tau_re_[k], ti = tau_im_[k];
    const double half = 0.5 * (tr * tr + ti * ti) * gamma;
    for (int i = first; i < n; ++i) {
      const double wr = tr * pre[i] - ti * pim[i] - half * vre[i];
      const double wi = tr * pim[i] + ti * pre[i] - half * vim[i];
      pre[i] = wr;
      pim[i] = wi;
    }
    for (int j = first; j < n; ++j)
      for (int i = first; i < n; ++i) {
        // v_i conj(w_j) + w_i conj(v_j)
        re_[i + j * n] -= vre[i] * pre[j] + vim[i] * pim[j] + pre[i] * vre[j] + pim[i] * vim[j];
        im_[i + j * n] -= vim[i] * pre[j] - vre[i] * pim[j] + pim[i] * vre[j] - pre[i] * vim[j];
      }
  }
  for (int k = 0; k < n; ++k) diag_[k] = re_[k + k * n];
}

// Q = H_0 (H_1 (... H_{n-2})), overwriting the working matrix.
void SmallHermitianEigen::accumulate_reflections() {
  const int n = n_;
  for (int j = 0; j < n * n; ++j) re_[j] = im_[j] = 0.0;
  for (int j = 0; j < n; ++j) re_[j + j * n] = 1.0;
  for (int k = n - 2; k >= 0; --k) {
    const double tr = tau_re_[k], ti = tau_im_[k];
    if (tr == 0.0 && ti == 0.0) continue;
    const int first = k + 1;
    const double* vre = hre_ + k * n;
    const double* vim = him_ + k * n;
    for (int j = first; j < n; ++j) {
      double* qre = re_ + j * n;
      double* qim = im_ + j * n;
      double sr = 0.0, si = 0.0;  // v^H q_j
      for (int i = first; i < n; ++i) {
        sr += vre[i] * qre[i] + vim[i] * qim[i];
        si += vre[i] * qim[i] - vim[i] * qre[i];
      }
      const double cr = tr * sr - ti * si, ci = tr * si + ti * sr;  // tau v^H q_j
      for (int i = first; i < n; ++i) {
        qre[i] -= cr * vre[i] - ci * vim[i];
        qim[i] -= cr * vim[i] + ci * vre[i];
      }
    }
  }
}

// Implicit symmetric QR steps with Wilkinson shifts on (diag_, sub_), the
// rotations accumulated in rot_ (Golub and Van Loan, algorithm 8.3.2).
bool SmallHermitianEigen::diagonalize() {
  const int n = n_;
  for (int j = 0; j < n * n; ++j) rot_[j] = 0.0;
  for (int j = 0; j < n; ++j) rot_[j + j * n] = 1.0;
  int end = n - 1;
  int steps = 0;
  while (end > 0) {
    for (int i = 0; i < end; ++i)
      if (std::abs(sub_[i]) <= kEps * (std::abs(diag_[i]) + std::abs(diag_[i + 1])) ||
          std::abs(sub_[i]) < kNegligible)
        sub_[i] = 0.0;
    while (end > 0 && sub_[end - 1] == 0.0) --end;
    if (end == 0) break;
    if (++steps > 30 * n) return false;
    int start = end - 1;
    while (start > 0 && sub_[start - 1] != 0.0) --start;
    // Wilkinson shift: the eigenvalue of the trailing 2x2 block nearer its
    // last diagonal entry.
    const double delta = 0.5 * (diag_[end - 1] - diag_[end]);
    const double e = sub_[end - 1];
    const double root = std::sqrt(delta * delta + e * e);
    const double shift =
        delta == 0.0 ? diag_[end] - std::abs(e)
                     : diag_[end] - e * e / (delta + std::copysign(root, delta));
    double x = diag_[start] - shift;
    double bulge = sub_[start];
    for (int k = start; k < end; ++k) {
      // The rotation G = [c s; -s c] on (k, k+1) with G^T (x, bulge) = (r, 0).
      const double r = std::sqrt(x * x + bulge * bulge);
      if (r == 0.0) break;
      const double c = x / r, s = -bulge / r;
      if (k > start) sub_[k - 1] = c * sub_[k - 1] - s * bulge;
      const double a = diag_[k], b = sub_[k], d = diag_[k + 1];
      diag_[k] = c * c * a - 2.0 * c * s * b + s * s * d;
      diag_[k + 1] = s * s * a + 2.0 * c * s * b + c * c * d;
      sub_[k] = c * s * (a - d) + (c * c - s * s) * b;
      if (k + 1 < end) {
        bulge = -s * sub_[k + 1];
        sub_[k + 1] *= c;
      }
      x = sub_[k];
      double* zk = rot_ + k * n;
      double* zl = rot_ + (k + 1) * n;
      for (int i = 0; i < n; ++i) {
        const double u = zk[i], w = zl[i];
        zk[i] = c * u - s * w;
        zl[i] = s * u + c * w;
      }
    }
  }
  return true;
}

// Eigenvalues ascending and V = Q Z.
void SmallHermitianEigen::sort_and_form_vectors() {
  const int n = n_;
  int order[kMaxOrder];
  for (int k = 0; k < n; ++k) order[k] = k;
  std::sort(order, order + n, [&](int a, int b) { return diag_[a] < diag_[b]; });
  for (int k = 0; k < n; ++k) {
    values_[k] = scale_ * diag_[order[k]];
    const double* zk = rot_ + order[k] * n;
    double* vr = vre_ + k * n;
    double* vi = vim_ + k * n;
    for (int i = 0; i < n; ++i) vr[i] = vi[i] = 0.0;
    for (int j = 0; j < n; ++j) {
      const double zj = zk[j];
      const double* qr = re_ + j * n;
      const double* qi = im_ + j * n;
      for (int i = 0; i < n; ++i) {
        vr[i] += qr[i] * zj;
        vi[i] += qi[i] * zj;
      }
    }
  }
}

int SmallHermitianEigen::negatives() const {
  int count = 0;
  while (count < n_ && values_[count] < 0.0) ++count;
  return count;
}

void SmallHermitianEigen::project_rows(const Eigen::Ref<const Eigen::VectorXd>& z,
                                       Eigen::Ref<Eigen::VectorXd> out) const {
  const int n = n_;
  const int neg = negatives();
  if (neg == 0) {
    if (out.data() != z.data()) out = z;
    return;
  }
  if (neg == n) {
    out.setZero();
    return;
  }
  // X+ = X - sum_{lambda < 0} lambda v v^H, or sum_{lambda > 0} lambda v v^H,
  // whichever sum is shorter.
  const bool subtract = neg <= n - neg;
  const int from = subtract ? 0 : neg, to = subtract ? neg : n;
  int k = 0;
  for (int j = 0; j < n; ++j) {
    double d = 0.0;
    for (int e = from; e < to; ++e) {
      const double vr = vre_[j + e * n], vi = vim_[j + e * n];
      d += values_[e] * (vr * vr + vi * vi);
    }
    out[k] = subtract ? z[k] - d : d;
    ++k;
    for (int i = j + 1; i < n; ++i, k += 2) {
      double sr = 0.0, si = 0.0;  // sum lambda v_i conj(v_j)
      for (int e = from; e < to; ++e) {
        const double ir = vre_[i + e * n], ii = vim_[i + e * n];
        const double jr = vre_[j + e * n], ji = vim_[j + e * n];
        sr += values_[e] * (ir * jr + ii * ji);
        si += values_[e] * (ii * jr - ir * ji);
      }
      out[k] = subtract ? z[k] - kSqrt2 * sr : kSqrt2 * sr;
      out[k + 1] = subtract ? z[k + 1] - kSqrt2 * si : kSqrt2 * si;
    }
  }
}

}  // namespace isac::conic
