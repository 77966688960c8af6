// The BCD loop (engine/algorithms/bcd.*) driven by beam and trajectory steps
// of known effect: a worse candidate is rejected and leaves the previous
// solution untouched, better ones are accepted, the history never decreases
// and stops at bcd_max_iterations + 1 entries. Then `twobf`, `proposed` and
// `a2c` end to end on small instances: finite, monotone from the BFWOT start,
// (8e)-(8h) on their trajectories, bit-identical repeats.
#include <catch2/catch.hpp>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/algorithms/bcd.hpp"
#include "engine/algorithms/fixed.hpp"
#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

namespace {

model::ScenarioParams small_params() {
  model::ScenarioParams p;
  p.slots = 10;
  p.horizon = 10;
  p.end = {100, 250, 150};
  p.algorithm.bcd_max_iterations = 4;
  return p;
}

algorithms::Candidate candidate(model::Trajectory t) {
  algorithms::Candidate c;
  c.trajectory = std::move(t);
  return c;
}

algorithms::BcdRules rules(const model::ScenarioParams& p, int patience, int start_patience) {
  algorithms::BcdRules r = algorithms::BcdRules::from(p);
  r.patience = patience;
  r.start_patience = start_patience;
  return r;
}

// The fixed beams with a fraction of P_max: more power, more rate.
beamforming::BeamformingResult fixed_beams_at(const model::ScenarioParams& p,
                                              const scenario::Realization& r,
                                              const std::vector<model::SlotChannels>& ch,
                                              double fraction) {
  model::ScenarioParams q = p;
  q.p_max = fraction * p.p_max;
  beamforming::BeamformingResult out;
  out.beams = algorithms::fixed_slot_beams(q, r, ch);
  return out;
}

// Small enough for the fast suite: every learner and beamforming setting cut.
model::ScenarioParams small_learned_params() {
  model::ScenarioParams p;
  p.slots = 10;
  p.horizon = 10;
  p.end = {100, 250, 150};
  p.crb_threshold = 5e-6;
  p.algorithm.bcd_max_iterations = 2;
  p.algorithm.bf_max_iterations = 3;
  p.algorithm.bf_comm_step = model::CommStep::closed_form;
  p.algorithm.rl_episodes = 3;
  p.algorithm.rl_hidden = 16;
  return p;
}

// A beam step whose every call has 10% more power than the last (from half
// of P_max): each candidate is better than the one before.
algorithms::BeamStep rising_power(const model::ScenarioParams& p, const scenario::Realization& r) {
  return [&p, &r, calls = 0](const model::Trajectory&, const std::vector<model::SlotChannels>& ch,
                             const std::vector<model::SlotBeams>&,
                             int) mutable { return fixed_beams_at(p, r, ch, 0.5 + 0.1 * calls++); };
}

// The straight line with every UAV 10 m higher in the middle slots: feasible.
model::Trajectory raised(const model::ScenarioParams& p) {
  model::Trajectory t = trajectory::straight_line(p);
  for (auto& path : t.uav)
    for (int n = 2; n + 2 <= p.slots; ++n) path[n].z += 10;
  return t;
}

// run_bcd whose k-th beamforming (0: the start) has the fixed beams at
// power(k) x P_max and whose every candidate is `raised`; rounds counts the
// trajectory steps.
algorithms::JobResult scripted_descent(const model::ScenarioParams& p,
                                       const scenario::Realization& r, double (*power)(int),
                                       int patience, int start_patience, int& rounds) {
  const algorithms::BeamStep beams =
      [&, calls = 0](const model::Trajectory&, const std::vector<model::SlotChannels>& ch,
                     const std::vector<model::SlotBeams>&,
                     int) mutable { return fixed_beams_at(p, r, ch, power(calls++)); };
  const algorithms::TrajectoryStep step = [&](const algorithms::RoundOutcome&) {
    ++rounds;
    return candidate(raised(p));
  };
  return algorithms::run_bcd(p, r, rules(p, patience, start_patience), beams, step);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("BCD: a candidate with a lower objective is rejected and the start is kept") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization r = scenario::make_realization(p, 3, 0);
  const model::Trajectory line = trajectory::straight_line(p);
  // Beams at full power on the straight line, at a tenth of it anywhere else.
  const algorithms::BeamStep beams = [&](const model::Trajectory& t,
                                         const std::vector<model::SlotChannels>& ch,
                                         const std::vector<model::SlotBeams>&, int) {
    const bool straight = t.uav[0][3].z == line.uav[0][3].z;
    return fixed_beams_at(p, r, ch, straight ? 1.0 : 0.1);
  };
  int rounds = 0;
  const algorithms::TrajectoryStep step = [&](const algorithms::RoundOutcome& last) {
    ++rounds;
    CHECK(last.round == rounds);
    CHECK_FALSE(last.last_accepted);
    CHECK(last.trajectory.uav[1][4].z == line.uav[1][4].z);
    return candidate(raised(p));
  };
  algorithms::BcdTrace trace;
  const algorithms::JobResult out = algorithms::run_bcd(p, r, rules(p, 0, 0), beams, step, &trace);
  REQUIRE(trace.rounds.size() == 2);
  CHECK_FALSE(trace.rounds[1].accepted);
  CHECK(trace.rounds[1].gain == 0);
  CHECK(trace.rounds[1].objective < trace.rounds[0].objective);
  const algorithms::JobResult fixed = algorithms::run_algorithm("fixed", p, r);
  CHECK(rounds == 1);  // a rejected round ends the descent
  REQUIRE(out.history.size() == 2);
  CHECK(out.history[0] == out.history[1]);
  CHECK(std::memcmp(&out.sum_rate, &fixed.sum_rate, sizeof(double)) == 0);
  CHECK(same_bits(out.trajectory, fixed.trajectory));
  CHECK(same_bits(out.slot_rates, fixed.slot_rates));
  // The rejected candidate is still the step's best flight, with its own
  // objective after beamforming.
  const model::Trajectory up = raised(p);
  const auto up_channels = algorithms::trajectory_channels(p, r, up);
  const algorithms::JobResult up_score = algorithms::score_solution(
      p, r, up, up_channels, fixed_beams_at(p, r, up_channels, 0.1).beams);
  CHECK(same_bits(out.learned_trajectory, up_score.trajectory));
  CHECK(out.learned_sum_rate == up_score.sum_rate);
  CHECK(out.learned_sum_rate < out.sum_rate);
}

TEST_CASE("BCD: better candidates are accepted until the maximum count") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization r = scenario::make_realization(p, 3, 1);
  const algorithms::BeamStep beams = rising_power(p, r);
  std::vector<double> gains_seen;
  const algorithms::TrajectoryStep step = [&](const algorithms::RoundOutcome& last) {
    if (last.round > 1) {
      CHECK(last.last_accepted);
      gains_seen.push_back(last.last_gain);
    }
    return candidate(last.round % 2 ? raised(p) : trajectory::straight_line(p));
  };
  algorithms::BcdTrace trace;
  const algorithms::JobResult out = algorithms::run_bcd(p, r, rules(p, 0, 0), beams, step, &trace);
  // Every candidate was accepted, so the best one is the solution.
  CHECK(same_bits(out.learned_trajectory, out.trajectory));
  CHECK(out.learned_sum_rate == out.sum_rate);
  REQUIRE(static_cast<int>(out.history.size()) == catalog::history_capacity("proposed", p));
  for (std::size_t k = 1; k < out.history.size(); ++k) CHECK(out.history[k] > out.history[k - 1]);
  CHECK(out.sum_rate == out.history.back());
  // The last accepted candidate (round 4: the straight line) is the solution.
  const model::Trajectory line = trajectory::straight_line(p);
  CHECK(out.trajectory[3 * 3 + 2] == line.uav[0][3].z);
  // The trace has the start and every round; each round saw the last gain.
  REQUIRE(trace.rounds.size() == out.history.size());
  REQUIRE(gains_seen.size() + 2 == trace.rounds.size());
  for (std::size_t k = 1; k < trace.rounds.size(); ++k) {
    CHECK(trace.rounds[k].accepted);
    CHECK(trace.rounds[k].gain == Approx(out.history[k] / out.history[k - 1] - 1));
    if (k + 1 < trace.rounds.size()) CHECK(gains_seen[k - 1] == trace.rounds[k].gain);
  }
  CHECK(trace.seconds(&algorithms::RoundTrace::beamforming_s) > 0);
  CHECK(trace.seconds(&algorithms::RoundTrace::scoring_s) > 0);
}

TEST_CASE("BCD: a gain below the tolerance ends the descent") {
  model::ScenarioParams p = small_params();
  p.algorithm.bcd_tolerance = 0.5;  // no 10% power step gains half the rate
  const scenario::Realization r = scenario::make_realization(p, 3, 2);
  const algorithms::BeamStep beams = rising_power(p, r);
  const algorithms::TrajectoryStep step = [&](const algorithms::RoundOutcome&) {
    return candidate(raised(p));
  };
  const algorithms::JobResult out = algorithms::run_bcd(p, r, rules(p, 0, 0), beams, step);
  REQUIRE(out.history.size() == 2);
  CHECK(out.history[1] > out.history[0]);
}

TEST_CASE("BCD: patience continues past rejected rounds, start patience only before a gain") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization r = scenario::make_realization(p, 3, 3);
  SECTION("patience") {
    // The start at 80 % of P_max; then a rejected candidate (10 %), an
    // accepted one (full power), and rejected ones.
    const auto power = [](int call) { return call == 0 ? 0.8 : call == 2 ? 1.0 : 0.1; };
    int impatient_rounds = 0, patient_rounds = 0;
    const algorithms::JobResult impatient = scripted_descent(p, r, power, 0, 0, impatient_rounds);
    const algorithms::JobResult patient = scripted_descent(p, r, power, 1, 0, patient_rounds);
    CHECK(impatient_rounds == 1);
    CHECK(impatient.history.size() == 2);
    // Rejected, accepted, then two rejected in a row end it.
    CHECK(patient_rounds == 4);
    REQUIRE(patient.history.size() == 5);
    CHECK(patient.history[1] == patient.history[0]);
    CHECK(patient.history[2] > patient.history[1]);
    CHECK(patient.history[4] == patient.history[2]);
    CHECK(patient.sum_rate > impatient.sum_rate);
    const model::Trajectory up = raised(p);
    CHECK(patient.trajectory[3 * 3 + 2] == up.uav[0][3].z);
  }
  SECTION("start patience") {
    // The start at 80 % of P_max; two rejected candidates (10 %), an accepted
    // one (full power), then rejected ones.
    const auto power = [](int call) { return call == 0 ? 0.8 : call == 3 ? 1.0 : 0.1; };
    int one_rounds = 0, two_rounds = 0;
    const algorithms::JobResult one = scripted_descent(p, r, power, 0, 1, one_rounds);
    const algorithms::JobResult two = scripted_descent(p, r, power, 0, 2, two_rounds);
    CHECK(one_rounds == 2);
    CHECK(one.sum_rate == one.history[0]);
    // Two rejections forgiven, the gain, then the first rejection ends it.
    CHECK(two_rounds == 4);
    REQUIRE(two.history.size() == 5);
    CHECK(two.history[2] == two.history[0]);
    CHECK(two.history[3] > two.history[2]);
    CHECK(two.history[4] == two.history[3]);
  }
}

TEST_CASE("BCD: rules out of range are refused by name") {
  algorithms::BcdRules ok;
  CHECK_NOTHROW(ok.validate());
  const auto refused = [](algorithms::BcdRules r, const char* field) {
    try {
      r.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  algorithms::BcdRules r;
  r.max_rounds = 0;
  CHECK(refused(r, "max_rounds"));
  r = {};
  r.tolerance = -1;
  CHECK(refused(r, "tolerance"));
  r = {};
  r.patience = -1;
  CHECK(refused(r, "patience"));
  r = {};
  r.start_patience = -1;
  CHECK(refused(r, "start_patience"));
}

TEST_CASE("BCD: an empty candidate ends the descent, whatever the patience") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization r = scenario::make_realization(p, 3, 3);
  const algorithms::BeamStep beams =
      [&, calls = 0](const model::Trajectory&, const std::vector<model::SlotChannels>& ch,
                     const std::vector<model::SlotBeams>&,
                     int) mutable { return fixed_beams_at(p, r, ch, calls++ == 0 ? 0.8 : 1.0); };
  int rounds = 0;
  const algorithms::TrajectoryStep step = [&](const algorithms::RoundOutcome& last) {
    ++rounds;
    return candidate(last.round == 1 ? raised(p) : model::Trajectory{});
  };
  const algorithms::JobResult out = algorithms::run_bcd(p, r, rules(p, 5, 0), beams, step);
  CHECK(rounds == 2);
  REQUIRE(out.history.size() == 2);
  CHECK(out.history[1] > out.history[0]);
}

TEST_CASE("twobf: a learned trajectory with the fixed beams, feasible and finite") {
  model::ScenarioParams p = small_params();
  p.algorithm.rl_episodes = 3;
  p.algorithm.rl_hidden = 16;
  for (int k = 0; k < 2; ++k) {
    const scenario::Realization r = scenario::make_realization(p, 5, k);
    const algorithms::JobResult out = algorithms::run_algorithm("twobf", p, r);
    CHECK(std::isfinite(out.sum_rate));
    CHECK(out.sum_rate > 0);
    REQUIRE(out.history.size() == 1);
    CHECK(out.history[0] == out.sum_rate);
    CHECK(out.violations.speed <= algorithms::kLengthTolerance);
    CHECK(out.violations.altitude <= algorithms::kLengthTolerance);
    CHECK(out.violations.endpoints <= algorithms::kLengthTolerance);
    CHECK(out.violations.separation <= algorithms::kLengthTolerance);
    CHECK(out.violations.power <= algorithms::kRelativeTolerance);
    // The same job again: bit-identical (the agent's seed is the job's).
    const algorithms::JobResult again = algorithms::run_algorithm("twobf", p, r);
    CHECK(same_bits(out.trajectory, again.trajectory));
    // It learned its own trajectory: not the straight line of `fixed`.
    CHECK_FALSE(same_bits(out.trajectory, algorithms::run_algorithm("fixed", p, r).trajectory));
  }
}

TEST_CASE("proposed and a2c: finite, monotone from the BFWOT start, feasible, repeatable") {
  const model::ScenarioParams p = small_learned_params();
  for (const char* name : {"proposed", "a2c"}) {
    for (int k = 0; k < 2; ++k) {
      INFO(name << ", realization " << k);
      const scenario::Realization r = scenario::make_realization(p, 8, k);
      const algorithms::JobResult out = algorithms::run_algorithm(name, p, r);
      REQUIRE(std::isfinite(out.sum_rate));
      REQUIRE(!out.history.empty());
      CHECK(static_cast<int>(out.history.size()) <= catalog::history_capacity(name, p));
      for (std::size_t i = 1; i < out.history.size(); ++i)
        CHECK(out.history[i] >= out.history[i - 1]);
      CHECK(out.history.back() == out.sum_rate);
      // history[0] is the BFWOT solution's objective.
      CHECK(out.history.front() == algorithms::run_algorithm("bfwot", p, r).sum_rate);
      for (double x : out.slot_rates) CHECK(std::isfinite(x));
      for (double x : out.trajectory) CHECK(std::isfinite(x));
      CHECK(out.violations.speed <= algorithms::kLengthTolerance);
      CHECK(out.violations.altitude <= algorithms::kLengthTolerance);
      CHECK(out.violations.endpoints <= algorithms::kLengthTolerance);
      CHECK(out.violations.separation <= algorithms::kLengthTolerance);
      const algorithms::JobResult again = algorithms::run_algorithm(name, p, r);
      CHECK(same_bits(out.history, again.history));
      CHECK(same_bits(out.trajectory, again.trajectory));
    }
  }
}
