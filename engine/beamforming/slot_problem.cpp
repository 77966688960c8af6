#include "engine/beamforming/slot_problem.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace isac::beamforming {

SlotProblem make_slot_problem(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                              const model::SlotChannels& channels) {
  SlotProblem sp;
  sp.uavs = p.uavs;
  sp.antennas = p.antennas;
  sp.user_uav = nodes.user_uav;
  sp.target_uav = nodes.target_uav;
  const double gain = std::sqrt(p.p_max / p.noise_power);
  sp.channel.reserve(channels.user.size());
  for (const model::CMatrix& h : channels.user) sp.channel.push_back(h * gain);
  sp.fisher.reserve(channels.targets.size());
  sp.need.reserve(channels.targets.size());
  std::vector<double> total_need(p.uavs, 0.0);
  for (std::size_t k = 0; k < channels.targets.size(); ++k) {
    const model::TargetSensing& t = channels.targets[k];
    const double largest =
        Eigen::SelfAdjointEigenSolver<model::CMatrix>(t.fisher_gain, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .maxCoeff();
    const double required = model::required_fisher_trace(t, p.noise_power, p.crb_threshold);
    // A target the UAV cannot see at all (zero Fisher gain) needs unbounded power.
    if (largest > 0) {
      sp.fisher.push_back(t.fisher_gain / largest);
      sp.need.push_back(required / (p.p_max * largest));
    } else {
      sp.fisher.push_back(t.fisher_gain);
      sp.need.push_back(std::numeric_limits<double>::infinity());
    }
    total_need[nodes.target_uav[k]] += sp.need.back();
  }
  sp.frozen.resize(p.uavs);
  for (int u = 0; u < p.uavs; ++u) sp.frozen[u] = total_need[u] > 1.0;
  return sp;
}

ScaledBeams to_scaled(const model::SlotBeams& beams, double p_max) {
  ScaledBeams out;
  out.user = beams.user / std::sqrt(p_max);
  out.target.reserve(beams.target.size());
  for (const model::CMatrix& i : beams.target) out.target.push_back(i / p_max);
  return out;
}

model::SlotBeams to_physical(const ScaledBeams& beams, double p_max) {
  model::SlotBeams out;
  out.user = beams.user * std::sqrt(p_max);
  out.target.reserve(beams.target.size());
  for (const model::CMatrix& i : beams.target) out.target.push_back(i * p_max);
  return out;
}

ReceivedPowers received_powers(const SlotProblem& sp, const ScaledBeams& beams) {
  const int users = sp.users();
  ReceivedPowers r;
  r.signal.setZero(users);
  r.theta.setOnes(users);
  for (int w = 0; w < users; ++w) {
    const model::CMatrix& h = sp.channel[sp.user_uav[w]];
    // |h_v^H g_w|^2 for every user v at once: one row of H^H g_w.
    const Eigen::VectorXd gains = (h.adjoint() * beams.user.col(w)).cwiseAbs2();
    r.theta += gains;
    r.theta[w] -= gains[w];
    r.signal[w] = gains[w];
  }
  for (int k = 0; k < sp.targets(); ++k) {
    const model::CMatrix& h = sp.channel[sp.target_uav[k]];
    for (int v = 0; v < users; ++v) r.theta[v] += model::hermitian_form(beams.target[k], h.col(v));
  }
  return r;
}

Eigen::VectorXd user_power(const SlotProblem& sp, const ScaledBeams& beams) {
  Eigen::VectorXd power = Eigen::VectorXd::Zero(sp.uavs);
  for (int v = 0; v < sp.users(); ++v) power[sp.user_uav[v]] += beams.user.col(v).squaredNorm();
  return power;
}

Eigen::VectorXd sensing_power(const SlotProblem& sp, const ScaledBeams& beams) {
  Eigen::VectorXd power = Eigen::VectorXd::Zero(sp.uavs);
  for (int k = 0; k < sp.targets(); ++k) power[sp.target_uav[k]] += beams.target[k].trace().real();
  return power;
}

model::CMatrix weighted_channel_gram(const SlotProblem& sp, int uav, const Eigen::VectorXd& w) {
  const model::CMatrix& h = sp.channel[uav];
  return h * w.asDiagonal() * h.adjoint();
}

std::vector<model::CMatrix> weighted_channel_grams(const SlotProblem& sp,
                                                   const Eigen::VectorXd& w) {
  std::vector<model::CMatrix> out;
  out.reserve(sp.uavs);
  for (int u = 0; u < sp.uavs; ++u) out.push_back(weighted_channel_gram(sp, u, w));
  return out;
}

Eigen::VectorXd remaining_power(const Eigen::VectorXd& used) {
  return (Eigen::VectorXd::Ones(used.size()) - used).cwiseMax(0.0);
}

std::vector<int> power_rows(const SlotProblem& sp, const std::vector<int>& owners, int& count) {
  std::vector<int> row(sp.uavs, -1);
  count = 0;
  for (int u : owners)
    if (row[u] < 0) row[u] = count++;
  return row;
}

}  // namespace isac::beamforming
