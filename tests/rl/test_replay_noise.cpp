#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <stdexcept>

#include "rl/ddpg/exploration_noise.hpp"
#include "rl/ddpg/replay_buffer.hpp"

using isac::rl::Minibatch;
using isac::rl::ReplayBuffer;
using isac::rl::Rng;

TEST_CASE("replay buffer keeps the newest transitions and samples all of them") {
  ReplayBuffer buf(5, 2, 1);
  Eigen::VectorXf o(2), n(2), a(1);
  for (int i = 0; i < 8; ++i) {
    o << float(i), float(-i);
    n << float(i + 1), 0;
    a << float(10 * i);
    buf.add(o, a, i, n, i == 7);
  }
  CHECK(buf.size() == 5);
  Minibatch mb(2, 1, 400);
  Rng rng(1);
  buf.sample(rng, mb);
  std::set<int> seen;
  for (int j = 0; j < mb.batch(); ++j) {
    const int i = static_cast<int>(mb.obs(0, j));
    seen.insert(i);
    CHECK(mb.obs(1, j) == -i);
    CHECK(mb.next_obs(0, j) == i + 1);
    CHECK(mb.action(0, j) == 10 * i);
    CHECK(mb.reward(0, j) == i);
    CHECK(mb.not_terminal(0, j) == (i == 7 ? 0.0f : 1.0f));
  }
  CHECK(seen == std::set<int>{3, 4, 5, 6, 7});
}

TEST_CASE("Gaussian and Ornstein-Uhlenbeck noise have their stationary variances") {
  Rng rng(4);
  const int n = 200000;
  for (auto kind : {isac::rl::NoiseKind::kGaussian, isac::rl::NoiseKind::kOrnsteinUhlenbeck}) {
    isac::rl::NoiseSettings s;
    s.kind = kind;
    s.sigma = 0.3;
    s.theta = 0.5;
    s.dt = 0.1;
    isac::rl::ExplorationNoise noise(s, 1);
    double sq = 0;
    Eigen::VectorXf x(1);
    for (int i = 0; i < n + 1000; ++i) {
      x.setZero();
      noise.perturb(rng, x);
      if (i >= 1000) sq += double(x[0]) * x[0];
    }
    // OU: x <- (1 - theta dt) x + sigma sqrt(dt) N has stationary variance
    // sigma^2 dt / (1 - (1 - theta dt)^2).
    const double expected = kind == isac::rl::NoiseKind::kGaussian
                                ? s.sigma * s.sigma
                                : s.sigma * s.sigma * s.dt / (1 - std::pow(1 - s.theta * s.dt, 2));
    CHECK(sq / n == Approx(expected).epsilon(0.05));
  }
}

TEST_CASE("stationary OU noise has the asked standard deviation and scales components") {
  Rng rng(9);
  isac::rl::NoiseSettings s = isac::rl::stationary_ou_noise(0.5, 0.05);
  s.component_scale = {1.0, 0.2};
  isac::rl::ExplorationNoise noise(s, 2);
  const int n = 400000;
  double sq0 = 0, sq1 = 0, lag = 0;
  Eigen::VectorXf x(2);
  float previous = 0;
  for (int i = 0; i < n + 2000; ++i) {
    x.setZero();
    noise.perturb(rng, x);
    if (i >= 2000) {
      sq0 += double(x[0]) * x[0];
      sq1 += double(x[1]) * x[1];
      lag += double(x[0]) * previous;
    }
    previous = x[0];
  }
  CHECK(std::sqrt(sq0 / n) == Approx(0.5).epsilon(0.05));
  CHECK(std::sqrt(sq1 / n) == Approx(0.1).epsilon(0.05));
  // One step's autocorrelation of an AR(1) process is 1 - theta.
  CHECK(lag / sq0 == Approx(0.95).epsilon(0.01));
  CHECK_THROWS_AS(isac::rl::stationary_ou_noise(0.5, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(isac::rl::stationary_ou_noise(0.5, 1.5), std::invalid_argument);
  isac::rl::NoiseSettings wrong = s;
  wrong.component_scale = {1.0};
  CHECK_THROWS_AS(isac::rl::ExplorationNoise(wrong, 2), std::invalid_argument);
}

TEST_CASE("Rng streams are reproducible, distinct and uniform") {
  Rng a(7, 3), b(7, 3), c(7, 4);
  bool differ = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    CHECK(x == b.next_u64());
    differ = differ || x != c.next_u64();
  }
  CHECK(differ);
  double s = 0, s2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double z = a.normal();
    s += z;
    s2 += z * z;
  }
  CHECK(std::abs(s / n) < 0.02);
  CHECK(s2 / n == Approx(1.0).epsilon(0.02));
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) ++counts[a.below(3)];
  for (int k : counts) CHECK(std::abs(k - 10000) < 400);
}
