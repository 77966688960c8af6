#pragma once
// The UAV trajectory environment of docs/model.md §6.6 (paper Algorithm 3): one
// episode flies all U UAVs through the N slots of one realization with the
// beams of each slot held fixed.
//
// Step n (n = 1..N) takes one action per UAV, (a_h, heading, H) from the tanh
// box (uav_env_projection.hpp), projects the desired waypoints so that (8e)-
// (8g) hold and slot N lands exactly on o_f (UAV u keeping its reach margin,
// reach_margins, so that UAVs racing back to o_f stay apart), moves a waypoint that comes
// within d_min of a UAV placed before it (in index order) to the nearest
// clear candidate among small shifts, projected again (8h where possible),
// and returns
//   reward = sum_v R_v[n] (the slot's sum rate, tau log2(1 + SINR), with the
//            fixed beams of slot n at the projected positions)
//          - penalty * (number of violated constraints in the slot)
//          - correction_penalty * sum_u |desired_u - projected_u| / (a_max tau).
// Violations counted per slot: each target whose CRB exceeds the threshold,
// each UAV whose energy used so far (flight of section 5 plus tau times its
// transmit power) exceeds the budget, each UAV whose desired step exceeds
// a_max tau (8e), and each pair of UAVs closer than d_min (8h, slots 1..N-1).
//
// The observation (all entries scaled to about [-1, 1]): UAV positions,
// user and target positions, the slot index, each UAV's remaining energy
// fraction, and the last slot's per-user spectral efficiency and per-target
// CRB margin log10(threshold / CRB) with the fixed beams.
#include <vector>

#include "engine/model/params.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"
#include "rl/envs/environment.hpp"

namespace isac::trajectory {

struct UavEnvSettings {
  double penalty = 10.0;            // xi, per violated constraint
  double correction_penalty = 1.0;  // per a_max tau of projection correction
  // Instead of beams held fixed as vectors, every slot uses the fixed beams
  // of docs/model.md §6.3 (model::fixed_beams: MRT and least-power steering)
  // computed from the channels at the positions actually flown: the beams a
  // TWOBF solution would transmit there, and the cheap re-adaptation of the
  // beams that the learned BCD's reward uses. The constructor's beams must
  // then be empty.
  bool fixed_beams_at_positions = false;
};

// What the last step scored, term by term.
struct UavStepReport {
  double sum_rate = 0.0;
  int crb_violations = 0;
  int energy_violations = 0;
  int speed_violations = 0;
  int separation_violations = 0;
  double correction = 0.0;  // sum_u |desired - projected| / (a_max tau)
  // What the flown slot earns: the reward without the correction term, which
  // scores the action rather than the flight (GreedyRecord ranks by it).
  double score = 0.0;
  double reward = 0.0;
};

class UavEnvironment final : public rl::Environment {
 public:
  // fading and beams hold one entry per slot (N; beams empty with
  // fixed_beams_at_positions). Throws std::invalid_argument if the sizes
  // disagree with p or o_f is not reachable from o_0.
  UavEnvironment(const model::ScenarioParams& p, model::GroundNodes nodes,
                 std::vector<model::SlotFading> fading, std::vector<model::SlotBeams> beams,
                 const UavEnvSettings& settings = {});

  int observation_size() const override;
  int action_size() const override { return 3 * p_.uavs; }
  // The start is deterministic (every UAV at o_0); rng is not used.
  void reset(rl::Rng& rng, rl::VectorRef<float> observation) override;
  rl::StepResult step(const rl::ConstVectorRef<float>& action,
                      rl::VectorRef<float> observation) override;

  // New fixed beams for the next episodes (after a beamforming step).
  void set_beams(std::vector<model::SlotBeams> beams);
  // Positions flown so far in this episode: o[0..n] for every UAV.
  const model::Trajectory& trajectory() const { return trajectory_; }
  const UavStepReport& last_step() const { return report_; }
  int slot() const { return slot_; }
  const model::ScenarioParams& params() const { return p_; }
  // Steps of one episode (N).
  int episode_length() const { return p_.slots; }

 private:
  void observe(rl::VectorRef<float> observation) const;
  void evaluate(const std::vector<model::Vec3>& positions, int slot_index);
  // (8h) where possible: moves a projected waypoint that is closer than d_min
  // to one of the first `count` UAVs already placed this slot. The waypoint
  // is UAV `count`'s (UAVs are placed in index order), so its shifts keep
  // that UAV's reach margin.
  model::Vec3 separate(const model::Vec3& from, const model::Vec3* previous,
                       const model::Vec3& waypoint, const std::vector<model::Vec3>& placed,
                       int count) const;

  model::ScenarioParams p_;
  model::GroundNodes nodes_;
  std::vector<model::SlotFading> fading_;
  std::vector<model::SlotBeams> beams_;
  UavEnvSettings settings_;
  model::LinkConstants link_;
  std::vector<double> reach_margin_;  // [U], project_waypoint's, from reach_margins
  model::Trajectory trajectory_;
  std::vector<double> energy_used_;  // [U], J
  model::SlotMetrics metrics_;       // of the last evaluated slot
  model::SlotBeams slot_beams_;      // fixed_beams_at_positions: those of the last slot
  UavStepReport report_;
  int slot_ = 0;
};

}  // namespace isac::trajectory
