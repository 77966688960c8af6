#include "engine/algorithms/sca.hpp"

#include <chrono>

#include "engine/trajectory/model_based/detour.hpp"

namespace isac::algorithms {

TrajectoryStep sca_trajectory_step(const model::ScenarioParams& p, const scenario::Realization& r,
                                   std::vector<ScaRound>* log) {
  const trajectory::ScaSettings settings = trajectory::sca_settings(p);
  // Whether the last round was an SCA step (its rejection ends the descent).
  return [&p, &r, settings, log, last_was_sca = false](const RoundOutcome& last) mutable {
    Candidate out;
    if (last_was_sca && !last.last_accepted) return out;
    if (last.round == 1) {
      // The detour's beams come from the round's full FP from the fixed beams.
      const auto t0 = std::chrono::steady_clock::now();
      trajectory::DetourStart detour = trajectory::detour_start(p, r.nodes, r.slots);
      out.phases = {
          {"merit", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
      if (!detour.trajectory.uav.empty()) {
        if (log) log->push_back({0, 0, 0, 0, true, detour.fractions});
        out.trajectory = std::move(detour.trajectory);
        return out;
      }
    }
    trajectory::ScaStepResult step =
        trajectory::sca_step(p, r.nodes, r.slots, last.trajectory, last.beams, settings);
    const double merit_s = out.phases.empty() ? 0.0 : out.phases[0].seconds;
    out.phases = {{"merit", merit_s + step.timing.merit_s},
                  {"projection", step.timing.projection_s}};
    if (step.kept == 0) return out;
    if (log)
      log->push_back({step.merit_start, step.merit_end, step.subproblems, step.kept, false, {}});
    last_was_sca = true;
    out.trajectory = std::move(step.trajectory);
    out.beam_start = std::move(step.beams);
    out.fp_iterations = settings.round_fp_iterations;
    return out;
  };
}

BcdRules sca_rules(const model::ScenarioParams& p) {
  BcdRules rules = BcdRules::from(p);
  rules.patience = 1;
  rules.start_patience = 0;
  return rules;
}

JobResult run_sca(const model::ScenarioParams& p, const scenario::Realization& r, BcdTrace* trace,
                  std::vector<ScaRound>* log) {
  return run_bcd(p, r, sca_rules(p), bcd_beam_step(p, r), sca_trajectory_step(p, r, log), trace);
}

}  // namespace isac::algorithms
