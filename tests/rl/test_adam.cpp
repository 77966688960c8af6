#include <catch2/catch.hpp>
#include <cmath>

#include "rl/nn/adam.hpp"

using isac::rl::AdamSettings;
using isac::rl::VectorX;

TEST_CASE("Adam's first steps match the closed form of Kingma and Ba") {
  // With constant gradient g the bias-corrected moments are exactly g and g^2,
  // so every step moves each coordinate by lr * g / (|g| + eps).
  AdamSettings<double> s;
  s.learning_rate = 0.01;
  VectorX<double> p(3), m = VectorX<double>::Zero(3), v = VectorX<double>::Zero(3);
  p << 1.0, -2.0, 0.5;
  VectorX<double> g(3);
  g << 0.3, -4.0, 1e-3;
  const VectorX<double> p0 = p;
  for (long t = 1; t <= 5; ++t) isac::rl::adam_step<double>(s, t, p, g, m, v);
  for (int i = 0; i < 3; ++i) {
    const double step = s.learning_rate * g[i] / (std::abs(g[i]) + s.epsilon);
    CHECK(p[i] == Approx(p0[i] - 5 * step).epsilon(1e-9));
  }
}

TEST_CASE("Adam minimises a badly scaled quadratic") {
  AdamSettings<double> s;
  s.learning_rate = 0.05;
  VectorX<double> p(2), m = VectorX<double>::Zero(2), v = VectorX<double>::Zero(2);
  p << 3.0, -5.0;
  VectorX<double> scale(2);
  scale << 1.0, 100.0;
  for (long t = 1; t <= 3000; ++t) {
    const VectorX<double> g = 2 * scale.cwiseProduct(p);
    isac::rl::adam_step<double>(s, t, p, g, m, v);
  }
  CHECK(p.cwiseAbs().maxCoeff() < 1e-2);
}
