// Each step's closed form against its conic program, on FP states of
// random realizations.
#include <catch2/catch.hpp>

#include "engine/beamforming/comm_step_closed_form.hpp"
#include "engine/beamforming/comm_step_conic.hpp"
#include "engine/beamforming/feasibility.hpp"
#include "engine/beamforming/sensing_step_conic.hpp"
#include "fixtures.hpp"

using namespace isac;
using namespace isac::beamforming;

namespace {

std::vector<model::CMatrix> outer_products(const model::CMatrix& beams) {
  std::vector<model::CMatrix> g;
  for (Eigen::Index v = 0; v < beams.cols(); ++v)
    g.push_back(beams.col(v) * beams.col(v).adjoint());
  return g;
}

}  // namespace

TEST_CASE("closed-form comm step equals the conic comm step", "[beamforming][steps]") {
  int compared = 0;
  for (int r = 0; r < 3; ++r) {
    const test::Case c = test::make_case(test::small_params(4), r);
    for (const test::StepState& s : test::collect_states(c, 3, StepKind::comm, {0, 3})) {
      const CommWeights cw = comm_weights(s.problem, s.beams, s.price);
      const CommProgram program = comm_program(s.problem, cw);
      conic::ConicSolution x;
      const double conic_value = -test::solve_tight(program.problem, &x);
      const std::vector<model::CMatrix> g = comm_covariances(s.problem, program, x.x);
      const model::CMatrix closed = comm_step_closed_form(s.problem, cw);
      const double closed_value = comm_surrogate(s.problem, cw, outer_products(closed));
      INFO("realization " << r << " iteration " << s.iteration << " slot " << s.slot);
      // The conic optimum, its covariances re-evaluated, and the closed form agree.
      CHECK(test::relative_error(comm_surrogate(s.problem, cw, g), conic_value) < 1e-6);
      CHECK(test::relative_error(closed_value, conic_value) < 1e-6);
      // The closed form meets the budget it was given.
      const Eigen::VectorXd power = user_power(s.problem, {closed, s.beams.target});
      for (int u = 0; u < s.problem.uavs; ++u) CHECK(power[u] <= cw.budget[u] * (1 + 1e-12));
      ++compared;
    }
  }
  CHECK(compared == 3 * 3 * 2);
}

TEST_CASE("closed-form sensing step equals the conic sensing step", "[beamforming][steps]") {
  int compared = 0;
  for (int r = 0; r < 3; ++r) {
    const test::Case c = test::make_case(test::small_params(4), r);
    for (const test::StepState& s : test::collect_states(c, 3, StepKind::sensing, {1, 2})) {
      const SensingWeights sw = sensing_weights(s.problem, s.beams, s.price);
      const SensingProgram program = sensing_program(s.problem, sw);
      const double conic_value = test::solve_tight(program.problem);
      const std::vector<model::CMatrix> closed =
          sensing_step_closed_form(s.problem, sw, s.beams.target);
      INFO("realization " << r << " iteration " << s.iteration << " slot " << s.slot);
      CHECK(test::relative_error(sensing_objective(s.problem, sw, closed), conic_value) < 1e-6);
      const ScaledBeams next{s.beams.user, closed};
      const Eigen::VectorXd power = sensing_power(s.problem, next);
      for (int u = 0; u < s.problem.uavs; ++u) {
        if (!s.problem.frozen[u]) CHECK(crbs_met(s.problem, next, u));
        CHECK(power[u] <= sw.budget[u] * (1 + 1e-12));
      }
      ++compared;
    }
  }
  CHECK(compared == 3 * 3 * 2);
}
