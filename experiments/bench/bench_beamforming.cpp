// Benchmark of the beamforming (engine/beamforming) on one default
// realization (U = 3, M = 3, V = (3,4,5), K = (2,3,4), N = 50), FP to
// convergence, one thread: the conic comm step and the closed-form comm step
// in the same run, each with its time split.
//
//   build/bench_beamforming [REALIZATIONS] [REPEAT] [FP_MAX]
//     REALIZATIONS (default 1): realizations 0..R-1 of seed 2026
//     REPEAT (default 3): runs per realization and path; the best time is kept
//     FP_MAX (default 200): bf_max_iterations; the FP stops earlier, when an
//       iteration gains less than bf_tolerance (1e-4), i.e. at convergence.
//       20 is the job files' default cap.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace {

using namespace isac;

struct Run {
  beamforming::BeamformingResult best;
  double sum_rate = 0;
};

Run run(const model::ScenarioParams& p, const scenario::Realization& r, int repeat) {
  const model::Trajectory trajectory = trajectory::straight_line(p);
  const std::vector<model::SlotChannels> channels =
      algorithms::trajectory_channels(p, r, trajectory);
  Run out;
  for (int i = 0; i < repeat; ++i) {
    beamforming::BeamformingResult bf =
        beamforming::optimize_beams(p, r.nodes, trajectory, channels);
    if (i == 0 || bf.timing.total_s < out.best.timing.total_s) out.best = std::move(bf);
  }
  out.sum_rate = algorithms::score_solution(p, r, trajectory, channels, out.best.beams).sum_rate;
  return out;
}

void print(const char* name, int realization, const Run& r) {
  const beamforming::BeamformingResult& b = r.best;
  const double rest = b.timing.total_s - b.timing.conic_s - b.timing.closed_form_s;
  std::printf(
      "%-11s r=%d total %7.3f s | conic %7.3f s  closed form %6.3f s  bookkeeping %6.3f s | "
      "FP iterations %3d  conic solves %5d (%.0f iterations each) | sum rate %.4f (start %.4f) "
      "rank ratio %.2e infeasible pairs %d\n",
      name, realization, b.timing.total_s, b.timing.conic_s, b.timing.closed_form_s, rest,
      b.fp_iterations, b.conic_solves,
      b.conic_solves ? static_cast<double>(b.conic_iterations) / b.conic_solves : 0.0, r.sum_rate,
      b.history.front(), b.rank_ratio, b.infeasible_pairs);
}

}  // namespace

int main(int argc, char** argv) {
  const int realizations = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
  const int repeat = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  model::ScenarioParams p;  // the defaults of docs/model.md §1
  p.algorithm.bf_max_iterations = argc > 3 ? std::max(1, std::atoi(argv[3])) : 200;
  for (int r = 0; r < realizations; ++r) {
    const scenario::Realization real = scenario::make_realization(p, 2026, r);
    p.algorithm.bf_comm_step = model::CommStep::conic;
    print("conic", r, run(p, real, repeat));
    p.algorithm.bf_comm_step = model::CommStep::closed_form;
    print("closed_form", r, run(p, real, repeat));
  }
  return 0;
}
