#include "engine/algorithms/sca.hpp"

#include <algorithm>
#include <chrono>

#include "engine/trajectory/detour.hpp"

namespace isac::algorithms {

JobResult run_sca(const model::ScenarioParams& p, const scenario::Realization& r,
                  ScaBcdTiming* timing) {
  const trajectory::ScaSettings settings = trajectory::sca_settings(p);
  ScaBcdTiming t;
  // A round's beam step starts from the trajectory step's tracked beams and
  // runs at most kRoundFpIterations FP iterations; with no such start (the
  // BFWOT start, the detour round) it runs the job's full FP from the fixed
  // beams.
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
  // The SCA step is deterministic: once one of its rounds is rejected, the
  // next would repeat it, so the descent ends (an empty candidate), as it
  // does when a step keeps no move. A rejected detour round is followed by
  // the SCA step from the line.
  model::Trajectory last_sca;
  const TrajectoryStep trajectory_step = [&](const model::Trajectory& current,
                                             const std::vector<model::SlotBeams>& beams,
                                             int round) {
    if (!last_sca.uav.empty() && current.uav != last_sca.uav) return model::Trajectory{};
    if (round == 1) {
      const auto t0 = std::chrono::steady_clock::now();
      trajectory::DetourStart detour = trajectory::detour_start(p, r.nodes, r.slots);
      t.step.merit_s +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!detour.trajectory.uav.empty()) {
        ScaRound record;
        record.detour = true;
        record.detour_fractions = detour.fractions;
        t.rounds.push_back(record);
        start.clear();
        return std::move(detour.trajectory);
      }
    }
    trajectory::ScaStepResult step =
        trajectory::sca_step(p, r.nodes, r.slots, current, beams, settings);
    t.step.merit_s += step.timing.merit_s;
    t.step.projection_s += step.timing.projection_s;
    if (step.kept == 0) return model::Trajectory{};
    t.rounds.push_back({step.merit_start, step.merit_end, step.subproblems, step.kept, false, {}});
    start = std::move(step.beams);
    last_sca = step.trajectory;
    return std::move(step.trajectory);
  };
  // Patience 1 lets a rejected detour round be followed by the SCA step.
  JobResult out = run_bcd(p, r, beam_step, trajectory_step, &t.bcd, 1);
  if (timing) *timing = t;
  return out;
}

}  // namespace isac::algorithms
