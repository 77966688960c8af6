#pragma once
// Scenario parameters of docs/model.md §1, in SI/linear units. The job-file
// layer (engine/sweep) converts dB/dBm keys; everything here is linear.
#include <array>
#include <vector>

namespace isac::model {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const Vec3&) const = default;
};

struct Point2 {
  double x = 0, y = 0;
};

// Rotary-wing propulsion constants of docs/model.md §5.
struct EnergyConstants {
  double c0 = 798.6;                 // blade profile power at hover (W)
  double c1 = 88.6;                  // induced power at hover (W)
  double c2 = 11.5;                  // climb/descent power per m/s (W s/m)
  double rotor_tip_speed = 120.0;    // U_tip (m/s)
  double fuselage_drag_ratio = 0.6;  // psi0
  double rotor_solidity = 0.005;     // r~
  double air_density = 1.226;        // rho (kg/m^3)
  double rotor_disc_area = 0.503;    // G (m^2)
  double hover_velocity = 4.3;       // a0 (m/s)
};

// How the optimizers run (job-file keys too, so a sweep can vary them).
enum class CommStep { conic, closed_form };

// The DDPG replay buffer and minibatch of the paper, defaults of the
// scenario's replay_size and batch_size and of the learners' settings.
inline constexpr int kPaperReplaySize = 1600;
inline constexpr int kPaperBatchSize = 32;

struct AlgorithmSettings {
  int bf_max_iterations = 100;  // FP iterations (communication + sensing step), a cap
  double bf_tolerance = 1e-4;   // stop when the relative objective gain is below
  CommStep bf_comm_step = CommStep::closed_form;  // the G-update: conic program or its closed form
  double bf_relaxation = 0.5;   // fraction of the way each comm step moves the user beams
  int bcd_max_iterations = 8;   // beamforming/trajectory rounds of `proposed`, `a2c`
  double bcd_tolerance = 1e-3;  // stop when the relative objective gain is below
  int bcd_patience = 0;         // rejected rounds in a row `proposed`, `a2c` go on after
  int bcd_start_patience = 2;   // rounds without gain forgiven until a round gains
  int rl_episodes = 70;         // training episodes of one trajectory step
  int rl_hidden = 64;           // width of each of the two hidden layers
  int rl_agents = 4;            // independent learners per trajectory step
};

// The per-UAV defaults for U UAVs (docs/model.md §1.1), the paper's at
// U = 3: users 3, 4, 5 and targets 2, 3, 4 repeating, and cluster centre u at
// x = 500 (u + 1) / (U + 1) m, y = 125 m for even u and 400 m for odd u,
// beside the default line y = 250 m from x = 0 to 500 m.
std::vector<int> default_users_per_uav(int uavs);
std::vector<int> default_targets_per_uav(int uavs);
std::vector<Point2> default_cluster_centres(int uavs);

struct ScenarioParams {
  int uavs = 3;
  int antennas = 3;
  std::vector<int> users_per_uav = default_users_per_uav(3);
  std::vector<int> targets_per_uav = default_targets_per_uav(3);
  double area_size = 500.0;
  Vec3 start{0, 250, 150};
  Vec3 end{500, 250, 150};
  double horizon = 50.0;
  int slots = 50;
  double speed_min = 10.0;
  double speed_max = 20.0;
  double heading_max = 5.0 * 3.14159265358979323846 / 12.0;
  // Largest heading change between consecutive slots that both move
  // horizontally; pi (the default) leaves it unbounded, as in the paper.
  double heading_change_max = 3.14159265358979323846;
  double altitude_min = 150.0;
  double altitude_max = 200.0;
  double speed_max_3d = 20.0;
  double separation_min = 5.0;
  double alpha0 = 1e-7;        // -70 dB
  double noise_power = 1e-14;  // -110 dBm in W
  double p_max = 1.0;          // 30 dBm in W
  double los_c = 11.95;
  double los_d = 0.136;
  double kappa = 1.0;
  double rcs = 0.0199526231496888;  // -17 dBsm in m^2
  double crb_threshold = 1e-6;      // rad^2
  double energy_budget = 44e3;      // J per UAV
  EnergyConstants energy;
  int replay_size = kPaperReplaySize;
  int batch_size = kPaperBatchSize;
  AlgorithmSettings algorithm;
  std::vector<Point2> cluster_centres = default_cluster_centres(3);
  double user_radius = 50.0;
  double target_radius = 100.0;

  double slot_duration() const { return horizon / slots; }
  int total_users() const;
  int total_targets() const;
};

}  // namespace isac::model
