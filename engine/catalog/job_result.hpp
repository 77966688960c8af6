#pragma once
// What one job (parameter point x realization x algorithm) produces. The
// sweep and io layers store these; they never look inside the physics.
#include <cstdint>
#include <vector>

namespace isac::algorithms {

enum class JobStatus : std::int32_t {
  ok = 0,         // every constraint met
  crb_unmet = 1,  // some (slot, target) CRB could not be met within P_max; best effort
  violated = 2,   // some other constraint of (8c)-(8h) is violated
  failed = 3,     // the algorithm could not produce a result (numerical failure)
};

const char* to_string(JobStatus s);

// Largest violation of each constraint family, in its own unit, 0 when met.
struct ConstraintViolations {
  double power = 0;       // (8c) max over u, n of (power - P_max) / P_max
  double energy = 0;      // (8d) max over u of (energy - E_th) / E_th
  double speed = 0;       // (8e) max over u, n of (step - a_max tau) in m
  double altitude = 0;    // (8g) max distance outside [H_min, H_max] in m
  double separation = 0;  // (8h) max over n in 1..N-1 of (d_min - distance) in m
  double endpoints = 0;   // (8f) max distance of o[0], o[N] from o_0, o_f in m
};

// Per-job arrays are flat, row-major, with the shapes stated here; U, N and
// K_total are those of the job's parameter point.
struct JobResult {
  double sum_rate = 0;                  // sum_n sum_v R_v[n] (bit/Hz)
  double mean_spectral_efficiency = 0;  // sum_rate / (N tau) (bit/s/Hz)
  double crb_satisfaction = 0;          // fraction of (slot, target) pairs with CRB <= Gamma
  double worst_crb_margin = 0;          // min over (n, k) of (Gamma - CRB) / Gamma
  ConstraintViolations violations;
  // Beamforming diagnostics (0 for algorithms that extract no rank-one beams):
  double rank_ratio = 0;     // largest lambda2/lambda1 over every extracted covariance
  int infeasible_pairs = 0;  // (slot, UAV) pairs whose CRBs cannot all be met within P_max
  JobStatus status = JobStatus::ok;
  // The learned algorithms' best learner trajectory (highest objective after
  // beamforming over every trajectory step, kept even where the BCD rejected
  // it) and that objective; for the other algorithms, the job's own
  // trajectory and sum_rate.
  double learned_sum_rate = 0;
  double wall_time_s = 0;  // not a result: excluded from determinism checks

  std::vector<double> energy_per_uav;      // [U] total energy (J), flight + comm/sensing
  std::vector<double> trajectory;          // [U][N+1][3]
  std::vector<double> slot_rates;          // [N] sum rate of each slot (bit/Hz)
  std::vector<double> slot_crbs;           // [N][K_total] (rad^2)
  std::vector<double> users;               // [V_total][2] ground positions (m)
  std::vector<double> targets;             // [K_total][2] ground positions (m)
  std::vector<double> history;             // objective per iteration, length <= history capacity
  std::vector<double> learned_trajectory;  // [U][N+1][3], see learned_sum_rate
};

}  // namespace isac::algorithms
