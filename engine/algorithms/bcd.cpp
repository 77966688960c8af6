#include "engine/algorithms/bcd.hpp"

#include <chrono>
#include <cmath>
#include <limits>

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
                     model::Trajectory trajectory, const BeamStep& beam_step, BcdTiming& t) {
  auto start = Clock::now();
  const std::vector<model::SlotChannels> channels = trajectory_channels(p, r, trajectory);
  t.scoring_s += seconds_since(start);
  start = Clock::now();
  beamforming::BeamformingResult bf = beam_step(trajectory, channels);
  t.beamforming_s += seconds_since(start);
  start = Clock::now();
  Solution s{std::move(trajectory), std::move(bf.beams), {}};
  s.score = score_solution(p, r, s.trajectory, channels, s.beams);
  s.score.rank_ratio = bf.rank_ratio;
  s.score.infeasible_pairs = bf.infeasible_pairs;
  t.scoring_s += seconds_since(start);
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

int bcd_history_capacity(const model::ScenarioParams& p) {
  return p.algorithm.bcd_max_iterations + 1;
}

JobResult run_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                  const BeamStep& beam_step, const TrajectoryStep& trajectory_step,
                  BcdTiming* timing, int patience, int start_patience) {
  BcdTiming t;
  Solution current = solve_beams(p, r, trajectory::straight_line(p), beam_step, t);
  std::vector<double> history{current.score.sum_rate};
  // The trajectory steps' best candidate, accepted or not.
  std::vector<double> best_candidate;
  double best_candidate_rate = -std::numeric_limits<double>::infinity();
  int rejected_in_a_row = 0;
  bool gained = false;       // a round has gained at least bcd_tolerance
  int stalled_at_start = 0;  // rounds before that
  for (int round = 1; round <= p.algorithm.bcd_max_iterations; ++round) {
    const auto start = Clock::now();
    model::Trajectory candidate_path = trajectory_step(current.trajectory, current.beams, round);
    t.trajectory_s += seconds_since(start);
    if (candidate_path.uav.empty()) break;
    Solution candidate = solve_beams(p, r, std::move(candidate_path), beam_step, t);
    const double before = current.score.sum_rate;
    const bool accepted = acceptable(candidate.score, current.score);
    if (std::isfinite(candidate.score.sum_rate) && candidate.score.sum_rate > best_candidate_rate) {
      best_candidate_rate = candidate.score.sum_rate;
      best_candidate = candidate.score.trajectory;
    }
    if (accepted) current = std::move(candidate);
    history.push_back(current.score.sum_rate);
    const double gain = (current.score.sum_rate - before) / std::max(std::abs(before), 1e-300);
    rejected_in_a_row = accepted ? 0 : rejected_in_a_row + 1;
    const bool progress = accepted && gain >= p.algorithm.bcd_tolerance;
    gained = gained || progress;
    if (!gained && ++stalled_at_start <= start_patience) continue;
    if (rejected_in_a_row > patience || (accepted && !progress)) break;
  }
  if (timing) {
    timing->beamforming_s += t.beamforming_s;
    timing->trajectory_s += t.trajectory_s;
    timing->scoring_s += t.scoring_s;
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
