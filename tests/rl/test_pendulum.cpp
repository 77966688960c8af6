// Pendulum-v1 against steps worked by hand from gymnasium's published
// dynamics (classic_control/pendulum.py).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "rl/envs/pendulum.hpp"

using isac::rl::Pendulum;
using isac::rl::PendulumState;

TEST_CASE("one Pendulum step matches the hand-computed gymnasium update") {
  Pendulum p;
  p.set_state({0.5, 0.3});
  // thdot' = 0.3 + (15 sin 0.5 + 3 * 1.2) * 0.05, theta' = 0.5 + 0.05 thdot'
  const double reward = p.step_torque(1.2);
  CHECK(p.state().theta_dot == Approx(0.8395691538).epsilon(1e-9));
  CHECK(p.state().theta == Approx(0.5419784577).epsilon(1e-9));
  // The cost is on the pre-step state: 0.25 + 0.1 * 0.09 + 0.001 * 1.44.
  CHECK(reward == Approx(-0.26044).epsilon(1e-12));
}

TEST_CASE("Pendulum clips torque and speed and wraps the angle in the cost") {
  Pendulum p;
  p.set_state({std::numbers::pi / 2, 7.9});
  const double reward = p.step_torque(5.0);  // clipped to 2
  CHECK(p.state().theta_dot == 8.0);         // 7.9 + (15 + 6) * 0.05 = 8.95 -> 8
  CHECK(reward == Approx(-(std::pow(std::numbers::pi / 2, 2) + 0.1 * 7.9 * 7.9 + 0.004)));

  p.set_state({4.0, 0.0});
  const double r2 = p.step_torque(0.0);
  CHECK(r2 == Approx(-std::pow(4.0 - 2 * std::numbers::pi, 2)));
  CHECK(isac::rl::wrap_angle(-std::numbers::pi) == Approx(-std::numbers::pi));
  CHECK(isac::rl::wrap_angle(3 * std::numbers::pi) == Approx(-std::numbers::pi));
}

TEST_CASE("Pendulum episodes last 200 steps and reset inside the stated box") {
  Pendulum p;
  isac::rl::Rng rng(9);
  Eigen::VectorXf obs(3), a(1);
  a << 0.3f;
  double min_th = 10, max_th = -10, max_thd = 0;
  for (int e = 0; e < 200; ++e) {
    p.reset(rng, obs);
    min_th = std::min(min_th, p.state().theta);
    max_th = std::max(max_th, p.state().theta);
    max_thd = std::max(max_thd, std::abs(p.state().theta_dot));
    CHECK(obs[0] == Approx(std::cos(p.state().theta)));
    CHECK(obs[1] == Approx(std::sin(p.state().theta)));
  }
  CHECK(min_th >= -std::numbers::pi);
  CHECK(max_th <= std::numbers::pi);
  CHECK(min_th < -3.0);
  CHECK(max_th > 3.0);
  CHECK(max_thd <= 1.0);
  int steps = 0;
  for (;;) {
    ++steps;
    const auto r = p.step(a, obs);
    CHECK_FALSE(r.terminal);
    if (r.truncated) break;
  }
  CHECK(steps == 200);
  // The action box maps to the torque range: a = 0.3 is u = 0.6.
  p.set_state({0.0, 0.0});
  p.step(a, obs);
  CHECK(p.state().theta_dot == Approx(3.0 * 0.6 * 0.05));
}
