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
// Pivots of the L D L' recurrences are kept at least this far from zero.
constexpr double kPivotFloor = 1e-290;
// The residual ||T w - lambda w|| at which an eigenpair from extreme_pair is
// accepted, relative to ||T||: a few hundred roundings.
constexpr double kPairTolerance = 1e-13;

}  // namespace

bool SmallHermitianEigen::compute(const Eigen::Ref<const Eigen::VectorXd>& z, int n) {
  load(z, n);
  tridiagonalize();
  return decompose_tridiagonal();
}

bool SmallHermitianEigen::decompose_tridiagonal() {
  accumulate_reflections();
  if (!diagonalize()) return false;
  sort_and_form_vectors();
  return true;
}

void SmallHermitianEigen::load(const Eigen::Ref<const Eigen::VectorXd>& z, int n) {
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

// x <- H_k x = x - tau_k v_k (v_k^H x); H_k acts on the rows after k.
void SmallHermitianEigen::reflect(int k, double* xr, double* xi) const {
  const int n = n_;
  const double tr = tau_re_[k], ti = tau_im_[k];
  const double* vre = hre_ + k * n;
  const double* vim = him_ + k * n;
  double sr = 0.0, si = 0.0;  // v^H x
  for (int i = k + 1; i < n; ++i) {
    sr += vre[i] * xr[i] + vim[i] * xi[i];
    si += vre[i] * xi[i] - vim[i] * xr[i];
  }
  const double cr = tr * sr - ti * si, ci = tr * si + ti * sr;
  for (int i = k + 1; i < n; ++i) {
    xr[i] -= cr * vre[i] - ci * vim[i];
    xi[i] -= cr * vim[i] + ci * vre[i];
  }
}

// Q = H_0 (H_1 (... H_{n-2})), overwriting the working matrix.
void SmallHermitianEigen::accumulate_reflections() {
  const int n = n_;
  for (int j = 0; j < n * n; ++j) re_[j] = im_[j] = 0.0;
  for (int j = 0; j < n; ++j) re_[j + j * n] = 1.0;
  for (int k = n - 2; k >= 0; --k) {
    if (tau_re_[k] == 0.0 && tau_im_[k] == 0.0) continue;
    for (int j = k + 1; j < n; ++j) reflect(k, re_ + j * n, im_ + j * n);
  }
}

// Implicit symmetric QR steps with Wilkinson shifts on (diag_, sub_), the
// rotations accumulated in rot_ (Golub and Van Loan, algorithm 8.3.2).
bool SmallHermitianEigen::diagonalize() {
  const int n = n_;
  // Local copies: the stores into rot_ cannot alias them.
  double d[kMaxOrder], e[kMaxOrder];
  for (int i = 0; i < n; ++i) d[i] = diag_[i];
  for (int i = 0; i + 1 < n; ++i) e[i] = sub_[i];
  double* z = rot_;
  for (int j = 0; j < n * n; ++j) z[j] = 0.0;
  for (int j = 0; j < n; ++j) z[j + j * n] = 1.0;
  // The rotation G = [c s; -s c] on (k, k + 1) with G' (x, bulge) = (r, 0),
  // applied as T <- G' T G; returns false when the chase has nothing left to
  // remove.
  auto rotate = [&](int k, int start, int end, double& x, double& bulge) {
    const double r = std::sqrt(x * x + bulge * bulge);
    if (r == 0.0) return false;
    const double c = x / r, s = -bulge / r;
    if (k > start) e[k - 1] = c * e[k - 1] - s * bulge;
    const double a = d[k], b = e[k], f = d[k + 1];
    d[k] = c * c * a - 2.0 * c * s * b + s * s * f;
    d[k + 1] = s * s * a + 2.0 * c * s * b + c * c * f;
    e[k] = c * s * (a - f) + (c * c - s * s) * b;
    if (k + 1 < end) {
      bulge = -s * e[k + 1];
      e[k + 1] *= c;
    }
    x = e[k];
    double* zk = z + k * n;
    double* zl = z + (k + 1) * n;
    for (int i = 0; i < n; ++i) {
      const double u = zk[i], w = zl[i];
      zk[i] = c * u - s * w;
      zl[i] = s * u + c * w;
    }
    return true;
  };
  int end = n - 1;
  int steps = 0;
  while (end > 0) {
    for (int i = 0; i < end; ++i)
      if (std::abs(e[i]) <= kEps * (std::abs(d[i]) + std::abs(d[i + 1])) ||
          std::abs(e[i]) < kNegligible)
        e[i] = 0.0;
    while (end > 0 && e[end - 1] == 0.0) --end;
    if (end == 0) break;
    if (++steps > 30 * n) return false;
    int start = end - 1;
    while (start > 0 && e[start - 1] != 0.0) --start;
    // Wilkinson's shift: the eigenvalue of the trailing 2x2 block nearer its
    // last diagonal entry.
    const double delta = 0.5 * (d[end - 1] - d[end]);
    const double last = e[end - 1];
    const double root = std::sqrt(delta * delta + last * last);
    const double shift = delta == 0.0 ? d[end] - std::abs(last)
                                      : d[end] - last * last / (delta + std::copysign(root, delta));
    double x = d[start] - shift, bulge = e[start];
    for (int k = start; k < end && rotate(k, start, end, x, bulge); ++k) {
    }
  }
  for (int i = 0; i < n; ++i) diag_[i] = d[i];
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
  if (neg <= n - neg)
    write_rows(z, out, true, 0, neg);
  else
    write_rows(z, out, false, neg, n);
}

void SmallHermitianEigen::write_rows(const Eigen::Ref<const Eigen::VectorXd>& z,
                                     Eigen::Ref<Eigen::VectorXd> out, bool subtract, int from,
                                     int to) const {
  const int n = n_;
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

bool SmallHermitianEigen::project(const Eigen::Ref<const Eigen::VectorXd>& z, int n,
                                  Eigen::Ref<Eigen::VectorXd> out) {
  load(z, n);
  tridiagonalize();
  partial_ = true;
  const int neg = tridiagonal_negatives();
  if (neg == 0) {
    if (out.data() != z.data()) out = z;
    return true;
  }
  if (neg == n) {
    out.setZero();
    return true;
  }
  if (neg == 1 || neg == n - 1) {
    // X+ = X - lambda_min v v^H or lambda_max v v^H from the one eigenpair.
    const bool subtract = neg == 1;
    double w[kMaxOrder];
    double lambda = 0.0;
    if (extreme_pair(subtract ? -1.0 : 1.0, lambda, w)) {
      double* vr = vre_;
      double* vi = vim_;
      for (int i = 0; i < n; ++i) {
        vr[i] = w[i];
        vi[i] = 0.0;
      }
      for (int k = n - 2; k >= 0; --k)
        if (tau_re_[k] != 0.0 || tau_im_[k] != 0.0) reflect(k, vr, vi);
      values_[0] = scale_ * (subtract ? std::min(lambda, 0.0) : std::max(lambda, 0.0));
      write_rows(z, out, subtract, 0, 1);
      return true;
    }
  }
  partial_ = false;
  if (!decompose_tridiagonal()) return false;
  project_rows(z, out);
  return true;
}

// Sylvester's law of inertia on the pivots of T = L D L'.
int SmallHermitianEigen::tridiagonal_negatives() const {
  int count = 0;
  double q = 1.0;
  for (int i = 0; i < n_; ++i) {
    q = i == 0 ? diag_[0] : diag_[i] - sub_[i - 1] * (sub_[i - 1] / q);
    if (std::abs(q) < kPivotFloor) q = -kPivotFloor;
    count += q < 0.0;
  }
  return count;
}

// The largest eigenpair of sign * T: Laguerre's iteration on the
// characteristic polynomial from Gershgorin's upper bound (for a polynomial
// with real roots it decreases monotonically to the largest one, cubically
// near it), the polynomial's logarithmic derivatives through the pivots of
// sign * T - x I, which stay negative above the spectrum; then two steps of
// inverse iteration at the converged shift. Returns false if the residual
// of the pair is not at rounding level (the caller then decomposes fully).
bool SmallHermitianEigen::extreme_pair(double sign, double& lambda, double* w) const {
  const int n = n_;
  double d[kMaxOrder], e[kMaxOrder];
  for (int i = 0; i < n; ++i) d[i] = sign * diag_[i];
  for (int i = 0; i + 1 < n; ++i) e[i] = sign * sub_[i];
  double top = -std::numeric_limits<double>::infinity(), norm = 0.0;
  for (int i = 0; i < n; ++i) {
    const double radius = (i > 0 ? std::abs(e[i - 1]) : 0.0) + (i + 1 < n ? std::abs(e[i]) : 0.0);
    top = std::max(top, d[i] + radius);
    norm = std::max(norm, std::abs(d[i]) + radius);
  }
  if (norm == 0.0) return false;
  double x = top + kEps * norm;
  for (int iteration = 0; iteration < 60; ++iteration) {
    // q_i, q_i' and q_i'' (derivatives in x) of the pivots; g = p'/p and
    // h = -(p'/p)' summed from them.
    double q = d[0] - x, dq = -1.0, ddq = 0.0;
    if (!(q < 0.0)) break;
    double inv = 1.0 / q;
    double g = dq * inv, h = g * g;
    bool above = true;
    for (int i = 1; i < n; ++i) {
      const double e2 = e[i - 1] * e[i - 1];
      const double e2r2 = e2 * inv * inv;
      const double next_ddq = e2r2 * (ddq - 2.0 * dq * dq * inv);
      dq = -1.0 + e2r2 * dq;
      ddq = next_ddq;
      q = d[i] - x - e2 * inv;
      if (!(q < 0.0)) {
        above = false;
        break;
      }
      inv = 1.0 / q;
      const double t = dq * inv;
      g += t;
      h += t * t - ddq * inv;
    }
    if (!above || !(g > 0.0)) break;  // within rounding of the top eigenvalue
    const double step = n / (g + std::sqrt(std::max(0.0, (n - 1) * (n * h - g * g))));
    x -= step;
    if (step <= 2.0 * kEps * (std::abs(x) + norm)) break;
  }
  // Inverse iteration with sign * T - sigma I = L D L', sigma just above x so
  // that every pivot is negative.
  const double sigma = x + 2.0 * kEps * (std::abs(x) + norm);
  double pivot[kMaxOrder], l[kMaxOrder];
  pivot[0] = d[0] - sigma;
  for (int i = 1; i < n; ++i) {
    if (!(pivot[i - 1] < -kPivotFloor)) pivot[i - 1] = -kPivotFloor;
    l[i - 1] = e[i - 1] / pivot[i - 1];
    pivot[i] = d[i] - sigma - l[i - 1] * e[i - 1];
  }
  if (!(pivot[n - 1] < -kPivotFloor)) pivot[n - 1] = -kPivotFloor;
  // A start without symmetry, so as not to be orthogonal to a structured
  // eigenvector such as (1, -1).
  for (int i = 0; i < n; ++i) w[i] = 1.0 / (i + 1.5);
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (int i = 1; i < n; ++i) w[i] -= l[i - 1] * w[i - 1];
    for (int i = 0; i < n; ++i) w[i] /= pivot[i];
    for (int i = n - 2; i >= 0; --i) w[i] -= l[i] * w[i + 1];
    double largest = 0.0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(w[i]));
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      w[i] /= largest;
      sum += w[i] * w[i];
    }
    const double unit = 1.0 / std::sqrt(sum);
    for (int i = 0; i < n; ++i) w[i] *= unit;
  }
  // The Rayleigh quotient, and the residual that accepts the pair.
  double tw[kMaxOrder];
  double rayleigh = 0.0;
  for (int i = 0; i < n; ++i) {
    tw[i] = d[i] * w[i] + (i > 0 ? e[i - 1] * w[i - 1] : 0.0) + (i + 1 < n ? e[i] * w[i + 1] : 0.0);
    rayleigh += w[i] * tw[i];
  }
  double residual = 0.0;
  for (int i = 0; i < n; ++i) residual += (tw[i] - rayleigh * w[i]) * (tw[i] - rayleigh * w[i]);
  if (!(std::sqrt(residual) <= kPairTolerance * norm)) return false;
  lambda = sign * rayleigh;
  return true;
}

}  // namespace isac::conic
