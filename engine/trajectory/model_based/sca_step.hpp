#pragma once
// The trajectory step of `sca` (docs/model.md §6, "Trajectory optimization
// (sca)"): successive convex approximation with a trust region on a merit
// that re-adapts the current beams to the positions flown (model::BeamTracking).
//
// Each inner iteration linearizes the merit at the current trajectory and
// maximizes the linearization over the trust region: every free waypoint
// moves along its own gradient by at most the radius (waypoints with a tiny
// gradient proportionally less), with each UAV's direction projected onto
// the half-space where the linearized flight energy stays below its allowance. The moved trajectory
// is projected onto the convex set (8e)-(8g) (o[0], o[N] stay fixed: (8f)). The candidate is kept
// only if it meets (8d)-(8h) exactly (model::trajectory_violations, the energy model with P_max
// spent in every slot), every UAV whose beams met its CRBs can still meet them within P_max, and
// the merit rises; otherwise the radius halves. A kept step whose gain reaches 3/4 of the linear
// prediction doubles the radius.
#include <vector>

#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

struct ScaSettings {
  int iterations = 40;         // subproblems solved per step (kept or not)
  double initial_radius = 20;  // trust radius of the first subproblem (m)
  double min_radius = 0.05;    // the step ends when the radius falls below (m)
  double tolerance = 1e-4;     // ... or when a kept step gains less than this (relative)
  double smoothing = 5;        // mu of the step's metric |D|^2 + mu |differences of D|^2
  // FP iterations of the beam step after an SCA step (docs/model.md §6.7):
  // it continues from beams already aimed at the new positions, and the
  // descent's later rounds carry the FP on where a round stops it.
  int round_fp_iterations = 15;
};

ScaSettings sca_settings(const model::ScenarioParams& p);

struct ScaTiming {
  double merit_s = 0;       // merit and its gradient (and the candidates' checks)
  double projection_s = 0;  // directions, energy gradients, projections onto (8e)-(8g)
};

struct ScaStepResult {
  model::Trajectory trajectory;
  // The current beams tracked to `trajectory` (model::BeamTracking): (8b)
  // and (8c) met in every slot whose UAVs met them before.
  std::vector<model::SlotBeams> beams;
  double merit_start = 0;  // merit of the current trajectory with its beams (bit/Hz)
  double merit_end = 0;
  int subproblems = 0;
  int kept = 0;
  ScaTiming timing;
};

// `beams[n]` were designed for slot n at current.at(n + 1). The result meets
// (8d)-(8h) whenever `current` does (it is `current` if no step is kept).
ScaStepResult sca_step(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                       const std::vector<model::SlotFading>& fading,
                       const model::Trajectory& current, const std::vector<model::SlotBeams>& beams,
                       const ScaSettings& settings);

}  // namespace isac::trajectory
