#include "engine/model/slot_gradient.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "engine/model/position_physics.hpp"

namespace isac::model {
namespace {

template <typename T>
struct SlotValue {
  T sum_rate{};
  std::vector<T> sensing_power;
  bool feasible = true;
};

inline cdouble to_complex(const Complex<double>& z) {
  return {z.re, z.im};
}

// Re(x^H C x) for a row-major M x M matrix C.
template <typename T>
T quadratic_form(const ComplexVectorT<T>& x, const std::vector<Complex<T>>& c) {
  const std::size_t m = x.size();
  T sum(0.0);
  for (std::size_t i = 0; i < m; ++i) {
    Complex<T> row;
    for (std::size_t j = 0; j < m; ++j) row += c[i * m + j] * x[j];
    sum += (conj(x[i]) * row).re;
  }
  return sum;
}

template <typename T>
Complex<T> lift(const cdouble& z) {
  return Complex<T>(T(z.real()), T(z.imag()));
}

// The phase shift -pi (sin theta - sin theta_ref) per antenna index that keeps
// a beam's line-of-sight response towards a node at elevation theta.
template <typename T>
T tracking_phase(const T& elevation, const Vec3& reference, const Point2& node) {
  using std::sin;
  const double theta_ref = link_geometry(reference, node).elevation;
  return -std::numbers::pi * (sin(elevation) - std::sin(theta_ref));
}

// Gaussian elimination of the Hermitian positive definite row-major M x M
// matrix `a` (no pivoting needed); `use` receives a function that solves
// a x = rhs in place for any number of right-hand sides.
template <typename T, typename Use>
void solve_hermitian(std::vector<Complex<T>> a, int m, Use&& use) {
  for (int k = 0; k < m; ++k)
    for (int i = k + 1; i < m; ++i) {
      const Complex<T> f = a[i * m + k] / a[k * m + k];
      a[i * m + k] = f;
      for (int j = k + 1; j < m; ++j) a[i * m + j] = a[i * m + j] - f * a[k * m + j];
    }
  use([&](ComplexVectorT<T>& x) {
    for (int i = 1; i < m; ++i)
      for (int k = 0; k < i; ++k) x[i] = x[i] - a[i * m + k] * x[k];
    for (int i = m - 1; i >= 0; --i) {
      for (int j = i + 1; j < m; ++j) x[i] = x[i] - a[i * m + j] * x[j];
      x[i] = x[i] / a[i * m + i];
    }
  });
}

template <typename T>
SlotValue<T> slot_value(const std::vector<PositionT<T>>& o, const GroundNodes& nodes,
                        const SlotFading& fading, const SlotBeams& beams, const LinkConstants& k,
                        double tau, const BeamTracking* tracking, SlotBeams* tracked = nullptr) {
  const int uavs = static_cast<int>(o.size());
  const int users = static_cast<int>(nodes.users.size());
  const int targets = static_cast<int>(nodes.targets.size());
  const int m = static_cast<int>(beams.user.rows());
  SlotValue<T> out;
  out.sensing_power.assign(uavs, T(0.0));

  // Channels h[w * V + v] from UAV w to user v.
  std::vector<ComplexVectorT<T>> h(static_cast<std::size_t>(uavs) * users);
  std::vector<T> own_elevation(users);
  for (int w = 0; w < uavs; ++w) {
    for (int v = 0; v < users; ++v) {
      const LinkT<T> link = link_geometry_t(o[w], nodes.users[v]);
      h[w * users + v] = user_channel_t(link, fading.nlos_user[w].col(v), k.alpha0, k.los);
      if (nodes.user_uav[v] == w) own_elevation[v] = link.elevation;
    }
  }

  std::vector<ComplexVectorT<T>> g(users, ComplexVectorT<T>(m));
  std::vector<double> user_power(uavs, 0.0);
  const bool closed_form = tracking && !tracking->fp_weight.empty();
  for (int v = 0; v < users; ++v) {
    const int u = nodes.user_uav[v];
    user_power[u] += beams.user.col(v).squaredNorm();
    for (int a = 0; a < m; ++a) g[v][a] = lift<T>(beams.user(a, v));
    if (!tracking || closed_form) continue;
    const T phase = tracking_phase(own_elevation[v], tracking->reference[u], nodes.users[v]);
    for (int a = 0; a < m; ++a) g[v][a] = phasor<T>(static_cast<double>(a) * phase) * g[v][a];
  }
  // The closed-form user beams, scaled back to each UAV's user power.
  std::vector<T> fp_power(uavs, T(0.0));
  if (closed_form) {
    for (int u = 0; u < uavs; ++u) {
      std::vector<Complex<T>> b(m * m);
      for (int i = 0; i < m; ++i)
        b[i * m + i] = Complex<T>(T(tracking->fp_regularization[u]), T(0.0));
      for (int w = 0; w < users; ++w) {
        const ComplexVectorT<T>& hw = h[u * users + w];
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j)
            b[i * m + j] += tracking->fp_weight[w] * (hw[i] * conj(hw[j]));
      }
      solve_hermitian(b, m, [&](auto&& solve) {
        for (int v = 0; v < users; ++v) {
          if (nodes.user_uav[v] != u) continue;
          ComplexVectorT<T> x = h[u * users + v];
          for (Complex<T>& e : x) e = tracking->fp_coefficient[v] * e;
          solve(x);
          g[v] = x;
          for (const Complex<T>& e : x) fp_power[u] += norm(e);
        }
      });
    }
  }

  // Sum of the (tracked, rescaled) sensing covariances of each UAV.
  std::vector<std::vector<Complex<T>>> sensing(uavs, std::vector<Complex<T>>(m * m));
  for (int t = 0; t < targets; ++t) {
    const int u = nodes.target_uav[t];
    std::vector<Complex<T>> cov(m * m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) cov[i * m + j] = lift<T>(beams.target[t](i, j));
    const double trace = beams.target[t].trace().real();
    T scale(1.0);
    if (tracking) {
      const LinkT<T> link = link_geometry_t(o[u], nodes.targets[t]);
      const T phase = tracking_phase(link.elevation, tracking->reference[u], nodes.targets[t]);
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
          cov[i * m + j] = phasor<T>(static_cast<double>(i - j) * phase) * cov[i * m + j];
      if (tracking->adapt[u] && trace > 0) {
        const auto da = echo_derivative_t(link.elevation, fading.nlos_echo[t], k.kappa, k.los);
        const T fisher = fisher_trace_t(da, cov, m);
        const T beta = k.rcs / (2.0 * link.distance);
        // CRB with equality: tr(Q s I) = noise / (2 Gamma beta^2).
        if (!(value(fisher) > 0)) {
          out.feasible = false;
          return out;
        }
        scale = k.noise_power / ((2.0 * tracking->crb_threshold) * beta * beta * fisher);
      }
    }
    out.sensing_power[u] += trace * scale;
    for (int e = 0; e < m * m; ++e) sensing[u][e] += scale * cov[e];
    if constexpr (std::is_same_v<T, double>) {
      if (tracked) {
        tracked->target[t].resize(m, m);
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < m; ++j) tracked->target[t](i, j) = scale * to_complex(cov[i * m + j]);
      }
    }
  }

  // User beams of an adapted UAV share what sensing leaves of P_max.
  std::vector<T> user_scale(uavs, T(1.0));
  if (tracking) {
    for (int u = 0; u < uavs; ++u) {
      if (!tracking->adapt[u]) continue;
      if (value(out.sensing_power[u]) > tracking->p_max) {
        out.feasible = false;
        return out;
      }
      if (user_power[u] > 1e-12 * tracking->p_max)
        user_scale[u] = (tracking->p_max - out.sensing_power[u]) /
                        (closed_form ? fp_power[u] : T(user_power[u]));
    }
    if (closed_form)
      for (int u = 0; u < uavs; ++u)
        if (!tracking->adapt[u] && value(fp_power[u]) > 0)
          user_scale[u] = user_power[u] / fp_power[u];
  }
  if constexpr (std::is_same_v<T, double>) {
    if (tracked) {
      tracked->user.resize(m, users);
      for (int v = 0; v < users; ++v)
        for (int a = 0; a < m; ++a)
          tracked->user(a, v) = std::sqrt(user_scale[nodes.user_uav[v]]) * to_complex(g[v][a]);
    }
  }

  for (int v = 0; v < users; ++v) {
    T signal(0.0), interference(k.noise_power);
    for (int w = 0; w < users; ++w) {
      const int u = nodes.user_uav[w];
      const ComplexVectorT<T>& hv = h[u * users + v];
      Complex<T> inner;
      for (int a = 0; a < m; ++a) inner += conj(hv[a]) * g[w][a];
      const T received = user_scale[u] * norm(inner);
      if (w == v)
        signal += received;
      else
        interference += received;
    }
    for (int u = 0; u < uavs; ++u) interference += quadratic_form(h[u * users + v], sensing[u]);
    using std::log;
    out.sum_rate += (tau / std::numbers::ln2) * log(1.0 + signal / interference);
  }
  return out;
}

template <typename T>
std::vector<PositionT<T>> constant_positions(const std::vector<Vec3>& positions) {
  std::vector<PositionT<T>> o;
  for (const Vec3& p : positions) o.push_back({T(p.x), T(p.y), T(p.z)});
  return o;
}

template <int N>
Vec3 gradient_of(const Dual<N>& x, int offset) {
  return {x.d[offset], x.d[offset + 1], x.d[offset + 2]};
}

}  // namespace

SlotRateGradient slot_rate_gradient(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                                    const SlotFading& fading, const SlotBeams& beams,
                                    const LinkConstants& k, double tau,
                                    const BeamTracking* tracking, bool with_gradient) {
  const int uavs = static_cast<int>(positions.size());
  SlotRateGradient out;
  const SlotValue<double> plain =
      slot_value(constant_positions<double>(positions), nodes, fading, beams, k, tau, tracking);
  out.feasible = plain.feasible;
  if (!plain.feasible) {
    out.sum_rate = -std::numeric_limits<double>::infinity();
    return out;
  }
  out.sum_rate = plain.sum_rate;
  out.sensing_power = plain.sensing_power;
  if (!with_gradient) return out;
  out.gradient.resize(uavs);
  out.sensing_gradient.resize(uavs);
  // One forward pass per UAV, its x, y, H the three variables.
  for (int u = 0; u < uavs; ++u) {
    std::vector<PositionT<Dual<3>>> o = constant_positions<Dual<3>>(positions);
    o[u] = {Dual<3>::variable(positions[u].x, 0), Dual<3>::variable(positions[u].y, 1),
            Dual<3>::variable(positions[u].z, 2)};
    const SlotValue<Dual<3>> d = slot_value(o, nodes, fading, beams, k, tau, tracking);
    out.gradient[u] = gradient_of(d.sum_rate, 0);
    out.sensing_gradient[u] = gradient_of(d.sensing_power[u], 0);
  }
  return out;
}

SlotBeams tracked_beams(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                        const SlotFading& fading, const SlotBeams& beams, const LinkConstants& k,
                        const BeamTracking& tracking) {
  SlotBeams out;
  out.target.resize(beams.target.size());
  const SlotValue<double> v = slot_value(constant_positions<double>(positions), nodes, fading,
                                         beams, k, 1.0, &tracking, &out);
  return v.feasible ? out : beams;
}

void fit_fp_tracking(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                     const SlotFading& fading, const SlotBeams& beams, const LinkConstants& k,
                     BeamTracking& tracking) {
  const SlotChannels ch = slot_channels(positions, nodes, fading, k);
  const int uavs = static_cast<int>(positions.size());
  const int users = static_cast<int>(nodes.users.size());
  const SlotMetrics metrics = evaluate_slot(ch, beams, nodes, uavs, k.noise_power, 1.0);
  tracking.fp_weight.assign(users, 0.0);
  tracking.fp_coefficient.assign(users, 0.0);
  for (int v = 0; v < users; ++v) {
    const double signal = std::norm(ch.user[nodes.user_uav[v]].col(v).dot(beams.user.col(v)));
    const double chi = metrics.sinr[v];
    const double theta = chi > 0 ? signal / chi : k.noise_power;  // interference + noise
    const double psi = std::sqrt((1.0 + chi) * signal) / (signal + theta);
    tracking.fp_weight[v] = psi * psi;
    tracking.fp_coefficient[v] = psi * std::sqrt(1.0 + chi);
  }
  tracking.fp_regularization.assign(uavs, 0.0);
  for (int u = 0; u < uavs; ++u) {
    CMatrix b = CMatrix::Zero(ch.user[u].rows(), ch.user[u].rows());
    for (int w = 0; w < users; ++w)
      b += tracking.fp_weight[w] * ch.user[u].col(w) * ch.user[u].col(w).adjoint();
    double num = 0, den = 0;
    for (int v = 0; v < users; ++v) {
      if (nodes.user_uav[v] != u) continue;
      const CVector gv = beams.user.col(v);
      const CVector r = tracking.fp_coefficient[v] * ch.user[u].col(v) - b * gv;
      num += gv.dot(r).real();
      den += gv.squaredNorm();
    }
    // mu >= 0 (the power price), floored so that B + mu I stays well conditioned.
    const double floor = 1e-9 * b.trace().real() + 1e-300;
    tracking.fp_regularization[u] = std::max(den > 0 ? num / den : 0.0, floor);
  }
}

ScalarGradient crb_gradient(const Vec3& uav, const Point2& target, const CMatrix& echo_nlos,
                            const CMatrix& covariance, const LinkConstants& k) {
  using D = Dual<3>;
  const PositionT<D> o{D::variable(uav.x, 0), D::variable(uav.y, 1), D::variable(uav.z, 2)};
  const int m = static_cast<int>(covariance.rows());
  const LinkT<D> link = link_geometry_t(o, target);
  const auto da = echo_derivative_t(link.elevation, echo_nlos, k.kappa, k.los);
  std::vector<Complex<D>> cov(m * m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) cov[i * m + j] = lift<D>(covariance(i, j));
  const D fisher = fisher_trace_t(da, cov, m);
  ScalarGradient out;
  if (!(fisher.v > 0)) {
    out.value = std::numeric_limits<double>::infinity();
    return out;
  }
  const D beta = k.rcs / (2.0 * link.distance);
  const D crb = k.noise_power / (2.0 * beta * beta * fisher);
  out.value = crb.v;
  out.gradient = gradient_of(crb, 0);
  return out;
}

PathEnergyGradient path_energy_gradient(const std::vector<Vec3>& path, double tau,
                                        const EnergyConstants& c) {
  using D = Dual<6>;
  PathEnergyGradient out;
  out.gradient.assign(path.size(), Vec3{});
  for (std::size_t n = 1; n < path.size(); ++n) {
    const Vec3 &a = path[n - 1], &b = path[n];
    const D dx = D::variable(b.x, 3) - D::variable(a.x, 0);
    const D dy = D::variable(b.y, 4) - D::variable(a.y, 1);
    const D dz = D::variable(b.z, 5) - D::variable(a.z, 2);
    const D e = tau * flight_power_t(hypot(dx, dy) / tau, dz / tau, c);
    out.value += e.v;
    const Vec3 from = gradient_of(e, 0), to = gradient_of(e, 3);
    out.gradient[n - 1] = {out.gradient[n - 1].x + from.x, out.gradient[n - 1].y + from.y,
                           out.gradient[n - 1].z + from.z};
    out.gradient[n] = {out.gradient[n].x + to.x, out.gradient[n].y + to.y,
                       out.gradient[n].z + to.z};
  }
  return out;
}

}  // namespace isac::model
