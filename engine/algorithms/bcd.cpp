#include "engine/algorithms/bcd.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace isac::algorithms {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// One complete, scored solution of the descent.
struct Solution {
  model::Trajectory trajectory;
  std::vector<model::SlotBeams> beams;
  JobResult score;
};

Solution solve_beams(const model::ScenarioParams& p, const scenario::Realization& r,
                     Candidate candidate, const BeamStep& beam_step, RoundTrace& t) {
  auto start = Clock::now();
  const std::vector<model::SlotChannels> channels = trajectory_channels(p, r, candidate.trajectory);
  t.scoring_s += seconds_since(start);
  start = Clock::now();
  beamforming::BeamformingResult bf =
      beam_step(candidate.trajectory, channels, candidate.beam_start, candidate.fp_iterations);
  t.beamforming_s += seconds_since(start);
  t.fp_iterations = bf.fp_iterations;
  start = Clock::now();
  Solution s{std::move(candidate.trajectory), std::move(bf.beams), {}};
  s.score = score_solution(p, r, s.trajectory, channels, s.beams);
  s.score.rank_ratio = bf.rank_ratio;
  s.score.infeasible_pairs = bf.infeasible_pairs;
  t.scoring_s += seconds_since(start);
  t.objective = s.score.sum_rate;
  return s;
}

// Lower is more feasible: ok, then unmet CRBs, then violated constraints.
int infeasibility(JobStatus s) {
  switch (s) {
    case JobStatus::ok:
      return 0;
    case JobStatus::crb_unmet:
      return 1;
    case JobStatus::violated:
      return 2;
    case JobStatus::failed:
      return 3;
  }
  return 3;
}

bool no_less_feasible(const JobResult& candidate, const JobResult& current) {
  const int a = infeasibility(candidate.status), b = infeasibility(current.status);
  if (a != b) return a < b;
  return candidate.crb_satisfaction >= current.crb_satisfaction;
}

bool acceptable(const JobResult& candidate, const JobResult& current) {
  return std::isfinite(candidate.sum_rate) && candidate.sum_rate >= current.sum_rate &&
         no_less_feasible(candidate, current);
}

}  // namespace

BcdRules BcdRules::from(const model::ScenarioParams& p) {
  return {p.algorithm.bcd_max_iterations, p.algorithm.bcd_tolerance, p.algorithm.bcd_patience,
          p.algorithm.bcd_start_patience};
}

void BcdRules::validate() const {
  const auto fail = [](const char* what) {
    throw std::invalid_argument(std::string("BcdRules: ") + what);
  };
  if (max_rounds < 1) fail("max_rounds must be at least 1");
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    fail("tolerance must be finite and not negative");
  if (patience < 0) fail("patience must not be negative");
  if (start_patience < 0) fail("start_patience must not be negative");
}

BeamStep bcd_beam_step(const model::ScenarioParams& p, const scenario::Realization& r) {
  return [&p, &r](const model::Trajectory& path, const std::vector<model::SlotChannels>& channels,
                  const std::vector<model::SlotBeams>& start, int fp_iterations) {
    const std::vector<model::SlotBeams>* from = start.empty() ? nullptr : &start;
    if (fp_iterations <= 0 || fp_iterations >= p.algorithm.bf_max_iterations)
      return beamforming::optimize_beams(p, r.nodes, path, channels, from);
    model::ScenarioParams capped = p;
    capped.algorithm.bf_max_iterations = fp_iterations;
    return beamforming::optimize_beams(capped, r.nodes, path, channels, from);
  };
}

double BcdTrace::seconds(double RoundTrace::*phase) const {
  double s = 0;
  for (const RoundTrace& t : rounds) s += t.*phase;
  return s;
}

double BcdTrace::phase_seconds(const std::string& name) const {
  double s = 0;
  for (const RoundTrace& t : rounds)
    for (const StepPhase& ph : t.phases)
      if (ph.name == name) s += ph.seconds;
  return s;
}

JobResult run_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                  const BcdRules& rules, const BeamStep& beam_step,
                  const TrajectoryStep& trajectory_step, BcdTrace* trace) {
  rules.validate();
  BcdTrace local;
  BcdTrace& log = trace ? *trace : local;
  log.rounds.clear();
  log.rounds.emplace_back();
  Candidate line;
  line.trajectory = trajectory::straight_line(p);
  Solution current = solve_beams(p, r, std::move(line), beam_step, log.rounds.back());
  std::vector<double> history{current.score.sum_rate};
  // The trajectory steps' best candidate, accepted or not.
  std::vector<double> best_candidate;
  double best_candidate_rate = -std::numeric_limits<double>::infinity();
  int rejected_in_a_row = 0;
  bool gained = false;       // a round has gained at least the tolerance
  int stalled_at_start = 0;  // rounds before that
  bool last_accepted = false;
  double last_gain = 0;
  for (int round = 1; round <= rules.max_rounds; ++round) {
    RoundTrace t;
    const auto start = Clock::now();
    Candidate candidate = trajectory_step(
        RoundOutcome{round, current.trajectory, current.beams, last_accepted, last_gain});
    t.trajectory_s = seconds_since(start);
    t.phases = std::move(candidate.phases);
    if (candidate.trajectory.uav.empty()) break;
    Solution next = solve_beams(p, r, std::move(candidate), beam_step, t);
    const double before = current.score.sum_rate;
    t.accepted = acceptable(next.score, current.score);
    if (std::isfinite(next.score.sum_rate) && next.score.sum_rate > best_candidate_rate) {
      best_candidate_rate = next.score.sum_rate;
      best_candidate = next.score.trajectory;
    }
    if (t.accepted) current = std::move(next);
    history.push_back(current.score.sum_rate);
    t.gain = (current.score.sum_rate - before) / std::max(std::abs(before), 1e-300);
    last_accepted = t.accepted;
    last_gain = t.gain;
    const bool accepted = t.accepted;
    const double gain = t.gain;
    log.rounds.push_back(std::move(t));
    rejected_in_a_row = accepted ? 0 : rejected_in_a_row + 1;
    const bool progress = accepted && gain >= rules.tolerance;
    gained = gained || progress;
    if (!gained && ++stalled_at_start <= rules.start_patience) continue;
    if (rejected_in_a_row > rules.patience || (accepted && !progress)) break;
  }
  JobResult out = std::move(current.score);
  out.history = std::move(history);
  if (!best_candidate.empty()) {
    out.learned_trajectory = std::move(best_candidate);
    out.learned_sum_rate = best_candidate_rate;
  }
  return out;
}

}  // namespace isac::algorithms
