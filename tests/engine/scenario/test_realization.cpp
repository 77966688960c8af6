#include <catch2/catch.hpp>
#include <cmath>

#include "engine/scenario/realization.hpp"

using namespace isac;

TEST_CASE("random streams are pure functions of seed, path and counter") {
  scenario::RandomStream a(5, {1, 2, 3}), b(5, {1, 2, 3}), c(5, {1, 2, 4}), d(6, {1, 2, 3});
  for (int i = 0; i < 10; ++i) {
    const auto x = a.next_bits();
    CHECK(x == b.next_bits());
    CHECK(x != c.next_bits());
    CHECK(x != d.next_bits());
  }
}

TEST_CASE("uniform and complex normal draws have the right moments") {
  scenario::RandomStream s(42, {7});
  const int n = 200000;
  double su = 0, su2 = 0, re = 0, im = 0, power = 0, cross = 0;
  for (int i = 0; i < n; ++i) {
    const double u = s.uniform();
    REQUIRE(u > 0.0);
    REQUIRE(u < 1.0);
    su += u;
    su2 += u * u;
    const auto z = s.complex_normal();
    re += z.real();
    im += z.imag();
    power += std::norm(z);
    cross += z.real() * z.imag();
  }
  CHECK(su / n == Approx(0.5).margin(0.005));
  CHECK(su2 / n - (su / n) * (su / n) == Approx(1.0 / 12).margin(0.002));
  CHECK(re / n == Approx(0).margin(0.01));
  CHECK(im / n == Approx(0).margin(0.01));
  CHECK(power / n == Approx(1.0).margin(0.01));
  CHECK(cross / n == Approx(0).margin(0.01));
}

TEST_CASE("realizations use common random numbers across parameter points") {
  model::ScenarioParams p;
  const scenario::Realization base = scenario::make_realization(p, 3, 7);
  REQUIRE(base.nodes.users.size() == 12);
  REQUIRE(base.nodes.targets.size() == 9);
  REQUIRE(base.slots.size() == 50);

  model::ScenarioParams other = p;
  other.crb_threshold = 5e-6;
  other.p_max = 0.1;
  const scenario::Realization same = scenario::make_realization(other, 3, 7);
  CHECK(same.nodes.users[4].x == base.nodes.users[4].x);
  CHECK((same.slots[10].nlos_user[2].col(5) - base.slots[10].nlos_user[2].col(5)).norm() == 0.0);
  CHECK((same.slots[49].nlos_echo[8] - base.slots[49].nlos_echo[8]).norm() == 0.0);

  // UAV 0's users keep their draws when UAV 2 gets fewer users.
  model::ScenarioParams fewer = p;
  fewer.users_per_uav = {3, 4, 2};
  const scenario::Realization f = scenario::make_realization(fewer, 3, 7);
  for (int v = 0; v < 7; ++v) CHECK(f.nodes.users[v].y == base.nodes.users[v].y);
  CHECK((f.slots[0].nlos_user[1].col(2) - base.slots[0].nlos_user[1].col(2)).norm() == 0.0);

  // Another realization index is another draw.
  const scenario::Realization next = scenario::make_realization(p, 3, 8);
  CHECK(next.nodes.users[0].x != base.nodes.users[0].x);
}

TEST_CASE("users and targets lie in their discs and in the area") {
  model::ScenarioParams p;
  for (int r = 0; r < 50; ++r) {
    const scenario::Realization x = scenario::make_realization(p, 1, r);
    for (std::size_t v = 0; v < x.nodes.users.size(); ++v) {
      const auto& c = p.cluster_centres[x.nodes.user_uav[v]];
      CHECK(std::hypot(x.nodes.users[v].x - c.x, x.nodes.users[v].y - c.y) <= p.user_radius + 1e-9);
    }
    for (std::size_t t = 0; t < x.nodes.targets.size(); ++t) {
      const auto& q = x.nodes.targets[t];
      CHECK(q.x >= 0);
      CHECK(q.x <= p.area_size);
      CHECK(q.y >= 0);
      CHECK(q.y <= p.area_size);
    }
  }
}
