// Model checks against closed forms and finite differences (docs/model.md §2-5).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/model/energy.hpp"
#include "engine/model/fixed_beams.hpp"
#include "engine/model/sensing.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"

using namespace isac::model;

namespace {

CMatrix random_matrix(int m, unsigned seed) {
  std::srand(seed);
  return CMatrix::Random(m, m);
}

double max_abs(const CMatrix& a) {
  return a.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("elevation uses atan2 and the single-H distance") {
  const LinkGeometry g = link_geometry({30, 40, 150}, {0, 0});
  CHECK(g.horizontal == Approx(50));
  CHECK(g.distance == Approx(std::sqrt(50.0 * 50 + 150 * 150)));
  CHECK(g.elevation == Approx(std::asin(150 / g.distance)));
  const LinkGeometry above = link_geometry({7, 7, 150}, {7, 7});
  CHECK(above.elevation == Approx(std::numbers::pi / 2));
  CHECK(above.distance == Approx(150));
}

TEST_CASE("LoS probability matches the sigmoid in degrees") {
  const LosConstants k{11.95, 0.136};
  const double theta = 30.0 * std::numbers::pi / 180.0;
  CHECK(los_probability(theta, k) == Approx(1.0 / (1.0 + 11.95 * std::exp(-0.136 * (30 - 11.95)))));
  const double h = 1e-6;
  const double fd = (los_probability(theta + h, k) - los_probability(theta - h, k)) / (2 * h);
  CHECK(los_probability_derivative(theta, k) == Approx(fd).epsilon(1e-7));
}

TEST_CASE("dA/dtheta matches central finite differences") {
  const LosConstants k{11.95, 0.136};
  for (int m : {1, 3, 8}) {
    const CMatrix phi = random_matrix(m, 7 + m);
    for (double theta : {0.2, 0.7, 1.2, 1.5, 1.5707}) {
      for (double kappa : {1.0, 0.3}) {
        const double h = 1e-6;
        const CMatrix fd =
            (echo_response(theta + h, phi, kappa, k) - echo_response(theta - h, phi, kappa, k)) /
            (2 * h);
        const CMatrix an = echo_derivative(theta, phi, kappa, k);
        INFO("M=" << m << " theta=" << theta << " kappa=" << kappa);
        CHECK(max_abs(an - fd) <= 1e-7 * std::max(1.0, max_abs(an)));
      }
    }
  }
}

TEST_CASE("no NaN or infinity at and near theta = pi/2") {
  const LosConstants k{11.95, 0.136};
  const CMatrix phi = random_matrix(3, 3);
  for (double theta :
       {std::numbers::pi / 2, std::numbers::pi / 2 - 1e-12, std::numbers::pi / 2 - 1e-6}) {
    const CMatrix d = echo_derivative(theta, phi, k.c > 0 ? 1.0 : 0.0, k);
    CHECK(d.allFinite());
    CHECK(steering_vector_derivative(theta, 3).allFinite());
  }
  // A target straight below its UAV: finite Fisher gain and a finite CRB.
  const TargetSensing t =
      target_sensing(link_geometry({100, 100, 150}, {100, 100}), phi, 0.02, 1.0, k);
  CHECK(t.fisher_gain.allFinite());
  const CMatrix cov = CMatrix::Identity(3, 3) / 3.0;
  const double c = crb(t, cov, 1e-14);
  CHECK(std::isfinite(c));
  CHECK(c > 0);
}

TEST_CASE("CRB of a rank-one covariance equals the closed form") {
  const LosConstants k{11.95, 0.136};
  const CMatrix phi = random_matrix(3, 11);
  const LinkGeometry link = link_geometry({0, 0, 160}, {120, 40});
  const TargetSensing t = target_sensing(link, phi, 0.0199526, 1.0, k);
  const CVector b = steering_vector(0.4, 3) / std::sqrt(3.0);
  const double p = 0.3;
  const CMatrix cov = p * b * b.adjoint();
  // tr(A'^H A' p b b^H) = p ||A' b||^2 with A' from finite differences.
  const double h = 1e-6;
  const CMatrix da = (echo_response(link.elevation + h, phi, 1.0, k) -
                      echo_response(link.elevation - h, phi, 1.0, k)) /
                     (2 * h);
  const double beta = 0.0199526 / (2 * link.distance);
  const double expected = 1e-14 / (2 * beta * beta * p * (da * b).squaredNorm());
  CHECK(crb(t, cov, 1e-14) == Approx(expected).epsilon(1e-7));
  CHECK(std::isinf(crb(t, CMatrix::Zero(3, 3), 1e-14)));
  // The required trace turns CRB <= Gamma into a linear constraint.
  const double need = required_fisher_trace(t, 1e-14, 1e-6);
  const CMatrix exact = need / (b.adjoint() * t.fisher_gain * b).value().real() * b * b.adjoint();
  CHECK(crb(t, exact, 1e-14) == Approx(1e-6).epsilon(1e-12));
}

TEST_CASE("single-user SINR has the closed form P ||h||^2 / sigma^2 under MRT") {
  GroundNodes nodes;
  nodes.users = {{40, 30}};
  nodes.user_uav = {0};
  SlotFading fading;
  fading.nlos_user = {CMatrix::Constant(4, 1, cdouble(0.3, -0.2))};
  LinkConstants k;
  k.alpha0 = 1e-7;
  k.noise_power = 1e-14;
  k.los = {11.95, 0.136};
  const SlotChannels ch = slot_channels({{0, 0, 150}}, nodes, fading, k);
  const CVector h = ch.user[0].col(0);
  SlotBeams beams;
  beams.user = h * (std::sqrt(0.5) / h.norm());
  const SlotMetrics m = evaluate_slot(ch, beams, nodes, 1, 1e-14, 2.0);
  const double expected = 0.5 * h.squaredNorm() / 1e-14;
  CHECK(m.sinr[0] == Approx(expected).epsilon(1e-12));
  CHECK(m.rate[0] == Approx(2.0 * std::log2(1 + expected)).epsilon(1e-12));
  CHECK(m.power[0] == Approx(0.5));
}

TEST_CASE("interference is the incoherent sum of powers") {
  GroundNodes nodes;
  nodes.users = {{0, 0}, {50, 0}};
  nodes.user_uav = {0, 1};
  nodes.targets = {{20, 20}};
  nodes.target_uav = {1};
  const CVector g0 = CVector::Constant(2, cdouble(0.1, 0.2));
  const CVector g1 = CVector::Constant(2, cdouble(-0.3, 0.1));
  CMatrix i0(2, 2);
  i0 << 0.2, cdouble(0.05, 0.01), cdouble(0.05, -0.01), 0.1;
  SlotChannels ch;
  ch.user = {CMatrix(2, 2), CMatrix(2, 2)};
  ch.user[0] << cdouble(1e-4, 0), cdouble(0, 2e-4), cdouble(1e-4, 0), cdouble(0, 2e-4);
  ch.user[1] << cdouble(3e-4, 1e-4), cdouble(1e-4, -1e-4), cdouble(3e-4, 1e-4),
      cdouble(1e-4, -1e-4);
  ch.targets = {TargetSensing{CMatrix::Identity(2, 2), 1e-4, 1.0}};
  SlotBeams beams;
  beams.user.resize(2, 2);
  beams.user << g0, g1;
  beams.target = {i0};
  const SlotMetrics m = evaluate_slot(ch, beams, nodes, 2, 1e-14, 1.0);
  // user 0: own signal from UAV 0, interference from g1 and I0 sent by UAV 1.
  const CVector h00 = ch.user[0].col(0);
  const CVector h10 = ch.user[1].col(0);
  const double s = std::norm(h00.dot(g0));
  const double i = std::norm(h10.dot(g1)) + (h10.adjoint() * i0 * h10).value().real() + 1e-14;
  CHECK(m.sinr[0] == Approx(s / i).epsilon(1e-12));
  CHECK(m.power[1] == Approx(g1.squaredNorm() + 0.3));
}

TEST_CASE("flight energy of 50 one-second slots at 10 and 20 m/s") {
  const EnergyConstants c;
  Path slow, fast;
  for (int n = 0; n <= 50; ++n) {
    slow.push_back({10.0 * n, 0, 150});
    fast.push_back({20.0 * n, 0, 150});
  }
  CHECK(path_flight_energy(slow, 1.0, c) == Approx(42680).margin(10));
  CHECK(path_flight_energy(fast, 1.0, c) == Approx(44580).margin(10));
  // Climbing adds C2 |a_c| per second.
  CHECK(slot_flight_energy({0, 0, 150}, {10, 0, 160}, 1.0, c) -
            slot_flight_energy({0, 0, 150}, {10, 0, 150}, 1.0, c) ==
        Approx(11.5 * 10));
  // The induced term written directly, for a moderate speed.
  const double v = 12, a0 = c.hover_velocity;
  const double direct = c.c1 * std::sqrt(std::sqrt(1 + std::pow(v, 4) / (4 * std::pow(a0, 4))) -
                                         v * v / (2 * a0 * a0));
  const double rest = c.c0 * (1 + 3 * v * v / (c.rotor_tip_speed * c.rotor_tip_speed)) +
                      0.5 * c.fuselage_drag_ratio * c.rotor_solidity * c.air_density *
                          c.rotor_disc_area * v * v * v;
  CHECK(flight_power(v, 0, c) == Approx(direct + rest).epsilon(1e-12));
}

TEST_CASE("fixed beams meet the CRB with the least power and give users the rest") {
  const LosConstants k{11.95, 0.136};
  GroundNodes nodes;
  nodes.users = {{10, 10}, {30, -20}};
  nodes.user_uav = {0, 0};
  nodes.targets = {{60, 0}};
  nodes.target_uav = {0};
  SlotFading fading;
  fading.nlos_user = {CMatrix(3, 2)};
  fading.nlos_user[0] << cdouble(0.5, 0.1), cdouble(-0.2, 0.4), cdouble(0.5, 0.1),
      cdouble(-0.2, 0.4), cdouble(0.5, 0.1), cdouble(-0.2, 0.4);
  fading.nlos_echo = {random_matrix(3, 5)};
  LinkConstants lc{1e-7, 1e-14, 0.0199526, 1.0, k};
  const SlotChannels ch = slot_channels({{0, 0, 150}}, nodes, fading, lc);
  const SlotBeams b = fixed_beams(ch, nodes, 1, {1.0, 1e-14, 1e-6});
  const SlotMetrics m = evaluate_slot(ch, b, nodes, 1, 1e-14, 1.0);
  CHECK(m.crb[0] == Approx(1e-6).epsilon(1e-10));
  CHECK(m.power[0] == Approx(1.0).epsilon(1e-12));
  CHECK(b.user.col(0).squaredNorm() == Approx(b.user.col(1).squaredNorm()));
  // With an unreachable threshold the targets take everything, best effort.
  const SlotBeams starved = fixed_beams(ch, nodes, 1, {1.0, 1e-14, 1e-12});
  const SlotMetrics ms = evaluate_slot(ch, starved, nodes, 1, 1e-14, 1.0);
  CHECK(ms.power[0] == Approx(1.0).epsilon(1e-12));
  CHECK(ms.crb[0] > 1e-12);
  CHECK(starved.user.col(0).squaredNorm() == 0.0);
}

TEST_CASE("the least-power speed is the minimum of the flight power") {
  const EnergyConstants c;
  const double v = least_power_speed(c, 20);
  // A fine scan agrees, and the power is flat there (a minimum, not an end).
  double best = 0;
  for (int i = 0; i <= 20000; ++i)
    if (flight_power(i * 1e-3, 0, c) < flight_power(best, 0, c)) best = i * 1e-3;
  CHECK(v == Approx(best).margin(2e-3));
  CHECK(v > 5);
  CHECK(v < 15);
  CHECK(flight_power(v, 0, c) < flight_power(0, 0, c));
  const double h = 1e-3;
  CHECK(std::abs(flight_power(v + h, 0, c) - flight_power(v - h, 0, c)) / (2 * h) < 1e-2);
  // A speed cap below the minimum is the answer itself.
  CHECK(least_power_speed(c, 4) == Approx(4).margin(1e-6));
}

TEST_CASE(
    "the least sensing power meets the CRB along Q's top eigenvector, and no beam does better") {
  const LosConstants k{11.95, 0.136};
  const CMatrix phi = random_matrix(4, 21);
  const TargetSensing t =
      target_sensing(link_geometry({0, 0, 150}, {90, 60}), phi, 0.0199526, 1.0, k);
  const double least = least_sensing_power(t, 1e-14, 1e-6);
  const Eigen::SelfAdjointEigenSolver<CMatrix> eig(t.fisher_gain);
  const CVector top = eig.eigenvectors().col(3);
  CHECK(crb(t, least * top * top.adjoint(), 1e-14) == Approx(1e-6).epsilon(1e-10));
  // Steering beams and random unit beams all need at least as much.
  for (unsigned seed = 0; seed < 20; ++seed) {
    std::srand(seed + 100);
    const CVector b = seed == 0 ? CVector(steering_vector(t.elevation, 4) / 2.0)
                                : CVector(CVector::Random(4).normalized());
    const double power =
        required_fisher_trace(t, 1e-14, 1e-6) / (b.adjoint() * t.fisher_gain * b).value().real();
    CHECK(power >= least * (1 - 1e-12));
  }
  TargetSensing blind = t;
  blind.fisher_gain.setZero();
  CHECK(std::isinf(least_sensing_power(blind, 1e-14, 1e-6)));
}
