#pragma once
// One time slot: who is where, the fading draws, the channels they make, the
// beams, and the metrics of docs/model.md §3-4 for those beams.
#include <vector>

#include "engine/model/sensing.hpp"

namespace isac::model {

// Users and targets on the ground and the UAV each belongs to (0-based).
struct GroundNodes {
  std::vector<Point2> users;
  std::vector<int> user_uav;
  std::vector<Point2> targets;
  std::vector<int> target_uav;
};

// Per-user quantities are stored as the columns of one M x V_total matrix
// per UAV: one allocation per UAV and slot instead of one per link, and the
// interference of all user pairs is one matrix product.

// Small-scale draws of one slot: h~ from every UAV to every user, and the
// NLoS echo matrix Phi of every target at its own UAV.
struct SlotFading {
  std::vector<CMatrix> nlos_user;  // [U], M x V_total: column v is h~ from UAV u to user v
  std::vector<CMatrix> nlos_echo;  // [K_total], each M x M
};

struct SlotChannels {
  std::vector<CMatrix> user;           // [U], M x V_total: column v is the channel UAV u -> user v
  std::vector<TargetSensing> targets;  // [K_total]: at the target's own UAV
};

// Beams of one slot: g_v for every user and I_k for every target, each
// transmitted by the owner's UAV.
struct SlotBeams {
  CMatrix user;                 // M x V_total: column v is g_v
  std::vector<CMatrix> target;  // [K_total], each M x M, Hermitian PSD
};

struct SlotMetrics {
  std::vector<double> sinr;   // [V_total], linear
  std::vector<double> rate;   // [V_total], tau log2(1 + SINR) (bit/Hz)
  std::vector<double> crb;    // [K_total], rad^2, +inf without sensing power
  std::vector<double> power;  // [U], left side of (8c) (W)
};

// Physical constants the slot computations need, taken from ScenarioParams.
struct LinkConstants {
  double alpha0 = 0;
  double noise_power = 0;
  double rcs = 0;
  double kappa = 0;
  LosConstants los;
};

LinkConstants link_constants(const ScenarioParams& p);

SlotChannels slot_channels(const std::vector<Vec3>& uavs, const GroundNodes& nodes,
                           const SlotFading& fading, const LinkConstants& k);

SlotMetrics evaluate_slot(const SlotChannels& channels, const SlotBeams& beams,
                          const GroundNodes& nodes, int uavs, double noise_power, double tau);

}  // namespace isac::model
