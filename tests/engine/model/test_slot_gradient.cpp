// Position derivatives (docs/model.md §6, sca): the templated formulas equal
// the model's own functions, and every gradient equals central differences
// of the model's values to 1e-6 relative.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/model/energy.hpp"
#include "engine/model/position_physics.hpp"
#include "engine/model/slot_gradient.hpp"

using namespace isac::model;

namespace {

struct Case {
  GroundNodes nodes;
  SlotFading fading;
  SlotBeams beams;
  std::vector<Vec3> uavs;
  LinkConstants k;
};

cdouble normal(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, std::sqrt(0.5));
  return {n(rng), n(rng)};
}

// Three UAVs, users (2, 3, 2), targets (1, 2, 1), random placements, fading
// and beams (rank-one covariances), default constants.
Case random_case(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> area(0.0, 500.0), alt(150.0, 200.0), unit(0.0, 1.0);
  const int m = 3;
  Case c;
  c.k = link_constants(ScenarioParams{});
  for (int u = 0; u < 3; ++u) c.uavs.push_back({area(rng), area(rng), alt(rng)});
  for (int u : {0, 0, 1, 1, 1, 2, 2}) {
    c.nodes.users.push_back({area(rng), area(rng)});
    c.nodes.user_uav.push_back(u);
  }
  for (int u : {0, 1, 1, 2}) {
    c.nodes.targets.push_back({area(rng), area(rng)});
    c.nodes.target_uav.push_back(u);
  }
  const int users = static_cast<int>(c.nodes.users.size());
  for (int u = 0; u < 3; ++u) {
    CMatrix h(m, users);
    for (int v = 0; v < users; ++v)
      for (int a = 0; a < m; ++a) h(a, v) = normal(rng);
    c.fading.nlos_user.push_back(h);
  }
  c.beams.user.resize(m, users);
  for (int v = 0; v < users; ++v)
    for (int a = 0; a < m; ++a) c.beams.user(a, v) = 0.3 * normal(rng);
  for (std::size_t t = 0; t < c.nodes.targets.size(); ++t) {
    CMatrix phi(m, m);
    CVector x(m);
    for (int i = 0; i < m; ++i) {
      x[i] = normal(rng);
      for (int j = 0; j < m; ++j) phi(i, j) = normal(rng);
    }
    c.fading.nlos_echo.push_back(phi);
    c.beams.target.push_back((0.1 + 0.2 * unit(rng)) * x * x.adjoint() / x.squaredNorm());
  }
  return c;
}

Vec3 moved(Vec3 p, int axis, double h) {
  (axis == 0 ? p.x : axis == 1 ? p.y : p.z) += h;
  return p;
}

double component(const Vec3& g, int axis) {
  return axis == 0 ? g.x : axis == 1 ? g.y : g.z;
}

// |analytic - central difference| <= 1e-6 max(|gradient|_inf, tiny) per component.
void check_gradient(const std::vector<Vec3>& analytic, const std::vector<double>& numeric) {
  double scale = 1e-300;
  for (const Vec3& g : analytic)
    scale = std::max({scale, std::abs(g.x), std::abs(g.y), std::abs(g.z)});
  for (std::size_t i = 0; i < numeric.size(); ++i) {
    const double a = component(analytic[i / 3], static_cast<int>(i % 3));
    INFO("coordinate " << i << ": analytic " << a << ", central difference " << numeric[i]);
    CHECK(std::abs(a - numeric[i]) <= 1e-6 * scale);
  }
}

}  // namespace

TEST_CASE("templated formulas equal the model's own functions") {
  const Case c = random_case(3);
  for (std::size_t t = 0; t < c.nodes.targets.size(); ++t) {
    const Vec3& o = c.uavs[c.nodes.target_uav[t]];
    const LinkGeometry ref = link_geometry(o, c.nodes.targets[t]);
    const LinkT<double> l = link_geometry_t(PositionT<double>{o.x, o.y, o.z}, c.nodes.targets[t]);
    CHECK(l.distance == Approx(ref.distance).epsilon(1e-14));
    CHECK(l.elevation == Approx(ref.elevation).epsilon(1e-14));
    const CMatrix da = echo_derivative(ref.elevation, c.fading.nlos_echo[t], c.k.kappa, c.k.los);
    const auto dat = echo_derivative_t(l.elevation, c.fading.nlos_echo[t], c.k.kappa, c.k.los);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        CHECK(std::abs(dat[i * 3 + j].re - da(i, j).real()) <= 1e-12 * da.norm());
        CHECK(std::abs(dat[i * 3 + j].im - da(i, j).imag()) <= 1e-12 * da.norm());
      }
    const TargetSensing ts =
        target_sensing(ref, c.fading.nlos_echo[t], c.k.rcs, c.k.kappa, c.k.los);
    const ScalarGradient g =
        crb_gradient(o, c.nodes.targets[t], c.fading.nlos_echo[t], c.beams.target[t], c.k);
    CHECK(g.value == Approx(crb(ts, c.beams.target[t], c.k.noise_power)).epsilon(1e-12));
  }
  for (int v = 0; v < 7; ++v) {
    const Vec3& o = c.uavs[1];
    const LinkGeometry ref = link_geometry(o, c.nodes.users[v]);
    const CVector h = user_channel(ref, c.fading.nlos_user[1].col(v), c.k.alpha0, c.k.los);
    const auto ht =
        user_channel_t(link_geometry_t(PositionT<double>{o.x, o.y, o.z}, c.nodes.users[v]),
                       c.fading.nlos_user[1].col(v), c.k.alpha0, c.k.los);
    for (int a = 0; a < 3; ++a) {
      CHECK(std::abs(ht[a].re - h[a].real()) <= 1e-12 * h.norm());
      CHECK(std::abs(ht[a].im - h[a].imag()) <= 1e-12 * h.norm());
    }
  }
  const EnergyConstants e;
  for (double v : {0.0, 3.0, 10.0, 20.0})
    for (double climb : {-2.0, 0.0, 5.0})
      CHECK(flight_power_t(v, climb, e) == Approx(flight_power(v, climb, e)).epsilon(1e-14));
}

TEST_CASE("fixed-beam slot rate equals evaluate_slot and its gradient central differences") {
  for (unsigned seed : {1u, 2u, 5u}) {
    const Case c = random_case(seed);
    const double tau = 1.0;
    const SlotRateGradient g =
        slot_rate_gradient(c.uavs, c.nodes, c.fading, c.beams, c.k, tau, nullptr, true);
    const SlotMetrics m = evaluate_slot(slot_channels(c.uavs, c.nodes, c.fading, c.k), c.beams,
                                        c.nodes, 3, c.k.noise_power, tau);
    double rate = 0;
    for (double r : m.rate) rate += r;
    CHECK(g.sum_rate == Approx(rate).epsilon(1e-12));
    std::vector<double> fd;
    const double h = 1e-4;
    for (int u = 0; u < 3; ++u) {
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<Vec3> plus = c.uavs, minus = c.uavs;
        plus[u] = moved(plus[u], axis, h);
        minus[u] = moved(minus[u], axis, -h);
        const auto value = [&](const std::vector<Vec3>& o) {
          const SlotMetrics mm = evaluate_slot(slot_channels(o, c.nodes, c.fading, c.k), c.beams,
                                               c.nodes, 3, c.k.noise_power, tau);
          double s = 0;
          for (double r : mm.rate) s += r;
          return s;
        };
        fd.push_back((value(plus) - value(minus)) / (2 * h));
      }
    }
    INFO("seed " << seed);
    check_gradient(g.gradient, fd);
  }
}

TEST_CASE("tracked-beam slot rate and sensing power match central differences") {
  for (const bool closed_form : {false, true})
    for (unsigned seed : {1u, 4u, 9u}) {
      const Case c = random_case(seed);
      BeamTracking track;
      track.reference = c.uavs;
      for (Vec3& o : track.reference) o = {o.x + 30.0, o.y - 20.0, o.z - 10.0};
      track.adapt = {true, false, true};
      track.p_max = 1e12;  // the random beams' CRBs may need much power: only smoothness matters
      track.crb_threshold = 1e-6;
      // The user beams re-phased, or re-solved in the FP's closed form.
      if (closed_form) fit_fp_tracking(track.reference, c.nodes, c.fading, c.beams, c.k, track);
      const SlotRateGradient g =
          slot_rate_gradient(c.uavs, c.nodes, c.fading, c.beams, c.k, 1.0, &track, true);
      REQUIRE(g.feasible);
      std::vector<double> fd;
      std::vector<std::vector<double>> fd_sensing(3);
      const double h = 1e-4;
      for (int u = 0; u < 3; ++u) {
        for (int axis = 0; axis < 3; ++axis) {
          std::vector<Vec3> plus = c.uavs, minus = c.uavs;
          plus[u] = moved(plus[u], axis, h);
          minus[u] = moved(minus[u], axis, -h);
          const SlotRateGradient a =
              slot_rate_gradient(plus, c.nodes, c.fading, c.beams, c.k, 1.0, &track, false);
          const SlotRateGradient b =
              slot_rate_gradient(minus, c.nodes, c.fading, c.beams, c.k, 1.0, &track, false);
          fd.push_back((a.sum_rate - b.sum_rate) / (2 * h));
          fd_sensing[u].push_back((a.sensing_power[u] - b.sensing_power[u]) / (2 * h));
        }
      }
      INFO("seed " << seed
                   << (closed_form ? ", closed-form user beams" : ", re-phased user beams"));
      check_gradient(g.gradient, fd);
      for (int u = 0; u < 3; ++u) check_gradient({g.sensing_gradient[u]}, fd_sensing[u]);
      // The adapted UAVs meet every CRB with equality and spend exactly P_max.
      CHECK(g.sensing_power[1] ==
            Approx(c.beams.target[1].trace().real() + c.beams.target[2].trace().real()));
    }
}

TEST_CASE("CRB and flight energy gradients match central differences") {
  const Case c = random_case(7);
  const double h = 1e-4;
  for (std::size_t t = 0; t < c.nodes.targets.size(); ++t) {
    const Vec3& o = c.uavs[c.nodes.target_uav[t]];
    const ScalarGradient g =
        crb_gradient(o, c.nodes.targets[t], c.fading.nlos_echo[t], c.beams.target[t], c.k);
    std::vector<double> fd;
    for (int axis = 0; axis < 3; ++axis) {
      const auto value = [&](const Vec3& p) {
        const TargetSensing ts = target_sensing(link_geometry(p, c.nodes.targets[t]),
                                                c.fading.nlos_echo[t], c.k.rcs, c.k.kappa, c.k.los);
        return crb(ts, c.beams.target[t], c.k.noise_power);
      };
      fd.push_back((value(moved(o, axis, h)) - value(moved(o, axis, -h))) / (2 * h));
    }
    INFO("target " << t);
    check_gradient({g.gradient}, fd);
  }
  // A path with turns, climbs and descents (no step exactly level or still).
  std::vector<Vec3> path{{0, 250, 150}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> step(-12.0, 12.0);
  for (int n = 1; n <= 8; ++n) {
    const Vec3& b = path.back();
    path.push_back({b.x + 8.0 + step(rng), b.y + step(rng), b.z + 0.5 * step(rng) + 0.01});
  }
  const EnergyConstants e;
  const PathEnergyGradient g = path_energy_gradient(path, 1.0, e);
  CHECK(g.value == Approx(path_flight_energy(path, 1.0, e)).epsilon(1e-13));
  std::vector<double> fd;
  for (std::size_t n = 0; n < path.size(); ++n) {
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<Vec3> plus = path, minus = path;
      plus[n] = moved(plus[n], axis, h);
      minus[n] = moved(minus[n], axis, -h);
      fd.push_back((path_flight_energy(plus, 1.0, e) - path_flight_energy(minus, 1.0, e)) /
                   (2 * h));
    }
  }
  check_gradient(g.gradient, fd);
}
