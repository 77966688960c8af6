// model::trajectory_violations, the measure of (8d)-(8h) every algorithm's
// flight is checked with: the heading change between moving slots.
#include <catch2/catch.hpp>

#include "engine/model/trajectory.hpp"

using namespace isac;

TEST_CASE("trajectory_violations measures the heading change between moving slots") {
  model::ScenarioParams p;
  p.slots = 3;
  p.horizon = 3;
  p.start = {0, 0, 150};
  p.end = {20, 10, 150};
  p.uavs = 1;
  model::Trajectory t;
  // East, then north (a 90 degree turn), then a hover (no heading), then east.
  t.uav = {{{0, 0, 150}, {10, 0, 150}, {10, 10, 150}, {20, 10, 150}}};
  p.heading_change_max = 3.14159265358979323846;
  CHECK(model::trajectory_violations(t, p).heading == 0);
  p.heading_change_max = 1.0;
  CHECK(model::trajectory_violations(t, p).heading == Approx(3.14159265358979323846 / 2 - 1.0));
  t.uav = {{{0, 0, 150}, {10, 0, 150}, {10, 0, 150}, {20, 10, 150}}};
  CHECK(model::trajectory_violations(t, p).heading == 0);
}
