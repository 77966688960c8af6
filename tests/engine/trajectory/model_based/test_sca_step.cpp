// The sca trajectory step (docs/model.md §6.7): every kept iterate meets
// (8d)-(8h) exactly and the step never lowers its merit.
#include <catch2/catch.hpp>

#include "engine/trajectory/model_based/sca_step.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "tests/engine/trajectory/flight_checks.hpp"

using namespace isac;
using namespace isac::test;

TEST_CASE("the sca step keeps (8d)-(8h) exactly and raises its merit") {
  for (double heading : {3.14159265358979323846, 0.3}) {
    model::ScenarioParams p = small_params();
    p.heading_change_max = heading;
    for (int r = 0; r < 2; ++r) {
      const scenario::Realization real = scenario::make_realization(p, 31, r);
      const model::Trajectory line = trajectory::straight_line(p);
      const std::vector<model::SlotBeams> beams = line_beams(p, real, line);
      const trajectory::ScaStepResult step =
          trajectory::sca_step(p, real.nodes, real.slots, line, beams, trajectory::sca_settings(p));
      INFO("realization " << r << ", heading bound " << heading);
      CHECK(step.kept > 0);
      CHECK(step.merit_end > step.merit_start);
      check_flight(p, step.trajectory);
      REQUIRE(step.beams.size() == static_cast<std::size_t>(p.slots));
    }
  }
}
