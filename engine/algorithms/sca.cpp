#include "engine/algorithms/sca.hpp"

#include <algorithm>

namespace isac::algorithms {

JobResult run_sca(const model::ScenarioParams& p, const scenario::Realization& r,
                  ScaBcdTiming* timing) {
  const trajectory::ScaSettings settings = trajectory::sca_settings(p);
  ScaBcdTiming t;
  // The beam step of a round starts from the trajectory step's tracked beams
  // and runs at most kRoundFpIterations FP iterations; the BFWOT start,
  // before any step, runs the job's full FP from the fixed beams.
  model::ScenarioParams round_params = p;
  round_params.algorithm.bf_max_iterations =
      std::min(p.algorithm.bf_max_iterations, kRoundFpIterations);
  std::vector<model::SlotBeams> start;
  const BeamStep beam_step = [&](const model::Trajectory& path,
                                 const std::vector<model::SlotChannels>& channels) {
    beamforming::BeamformingResult bf =
        start.empty() ? beamforming::optimize_beams(p, r.nodes, path, channels)
                      : beamforming::optimize_beams(round_params, r.nodes, path, channels, &start);
    t.fp_iterations.push_back(bf.fp_iterations);
    return bf;
  };
  const TrajectoryStep trajectory_step = [&](const model::Trajectory& current,
                                             const std::vector<model::SlotBeams>& beams,
                                             int round) {
    trajectory::ScaSettings s = settings;
    s.detour_start = round == 1;
    trajectory::ScaStepResult step = trajectory::sca_step(p, r.nodes, r.slots, current, beams, s);
    t.step.merit_s += step.timing.merit_s;
    t.step.projection_s += step.timing.projection_s;
    t.rounds.push_back(
        {step.merit_start, step.merit_end, step.subproblems, step.kept, step.detour_fraction});
    start = std::move(step.beams);
    return std::move(step.trajectory);
  };
  JobResult out = run_bcd(p, r, beam_step, trajectory_step, &t.bcd);
  if (timing) *timing = t;
  return out;
}

}  // namespace isac::algorithms
