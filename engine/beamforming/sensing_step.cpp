#include "engine/beamforming/sensing_step.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "engine/beamforming/monotone_root.hpp"

namespace isac::beamforming {

SensingWeights sensing_weights(const SlotProblem& sp, const ScaledBeams& beams,
                               const Eigen::VectorXd& price) {
  const ReceivedPowers r = received_powers(sp, beams);
  // Minus the derivative of log(1 + S/Theta) at Theta0 (natural log; the
  // scale of the objective does not matter).
  const Eigen::VectorXd w = r.signal.cwiseQuotient(r.theta.cwiseProduct(r.signal + r.theta));
  SensingWeights sw;
  sw.cost = weighted_channel_grams(sp, w);
  sw.budget = remaining_power(user_power(sp, beams));
  sw.price = price;
  return sw;
}

double sensing_objective(const SlotProblem& sp, const SensingWeights& sw,
                         const std::vector<model::CMatrix>& covariances) {
  double value = 0;
  for (int k = 0; k < sp.targets(); ++k) {
    const int u = sp.target_uav[k];
    if (sp.frozen[u]) continue;
    value +=
        (sw.cost[u] * covariances[k]).trace().real() + sw.price[u] * covariances[k].trace().real();
  }
  return value;
}

model::CMatrix least_power_sensing(const SlotProblem& sp, int target) {
  const Eigen::SelfAdjointEigenSolver<model::CMatrix> eig(sp.fisher[target]);
  const model::CVector x = eig.eigenvectors().col(sp.antennas - 1);
  return (sp.need[target] / eig.eigenvalues()[sp.antennas - 1]) * (x * x.adjoint());
}

namespace {

// The rank-one minimizers of tr(C I_k) s.t. tr(Q_k I_k) >= need_k for
// C = W + d I, for every target of one UAV, in W's eigenbasis.
class UavSensing {
 public:
  UavSensing(const SlotProblem& sp, const SensingWeights& sw, int uav)
      : sp_(sp), eig_(sw.cost[uav]) {
    for (int k = 0; k < sp.targets(); ++k)
      if (sp.target_uav[k] == uav) targets_.push_back(k);
    base_ =
        eig_.eigenvalues().cwiseMax(0.0) + Eigen::VectorXd::Constant(sp.antennas, sw.price[uav]);
    // A floor keeps C positive definite when W is singular (few users with
    // signal): among the minimizers it then picks the least power.
    floor_ = 1e-13 * (base_.maxCoeff() + 1.0);
  }

  const std::vector<int>& targets() const { return targets_; }

  // Beam of target index j for multiplier mu; its power in `power`.
  model::CMatrix beam(std::size_t j, double mu, double& power) const {
    const Eigen::VectorXd root =
        (base_ + Eigen::VectorXd::Constant(base_.size(), mu)).cwiseMax(floor_).cwiseSqrt();
    const model::CMatrix& v = eig_.eigenvectors();
    // C^{-1/2} = V diag(1/root) V^H; M = C^{-1/2} Q C^{-1/2}.
    const model::CMatrix half = v * root.cwiseInverse().asDiagonal() * v.adjoint();
    const int k = targets_[j];
    const Eigen::SelfAdjointEigenSolver<model::CMatrix> top(half * sp_.fisher[k] * half);
    const int n = sp_.antennas;
    const double lambda = top.eigenvalues()[n - 1];
    const model::CVector x = half * top.eigenvectors().col(n - 1);
    power = sp_.need[k] * x.squaredNorm() / lambda;
    return (sp_.need[k] / lambda) * (x * x.adjoint());
  }

  double total_power(double mu) const {
    double total = 0, p = 0;
    for (std::size_t j = 0; j < targets_.size(); ++j) {
      beam(j, mu, p);
      total += p;
    }
    return total;
  }

 private:
  const SlotProblem& sp_;
  Eigen::SelfAdjointEigenSolver<model::CMatrix> eig_;
  std::vector<int> targets_;
  Eigen::VectorXd base_;
  double floor_ = 0;
};

}  // namespace

std::vector<model::CMatrix> sensing_step_closed_form(const SlotProblem& sp,
                                                     const SensingWeights& sw,
                                                     const std::vector<model::CMatrix>& current) {
  std::vector<model::CMatrix> out = current;
  for (int u = 0; u < sp.uavs; ++u) {
    if (sp.frozen[u]) continue;
    const UavSensing uav(sp, sw, u);
    if (uav.targets().empty()) continue;
    double least = 0;
    for (int k : uav.targets()) least += sp.need[k];
    if (!(least < sw.budget[u])) {
      for (int k : uav.targets()) out[k] = least_power_sensing(sp, k);
      continue;
    }
    const double scale = sw.cost[u].trace().real() + sw.price[u] + 1.0;
    const double mu = least_feasible_multiplier([&](double m) { return uav.total_power(m); },
                                                sw.budget[u], scale);
    double p = 0;
    for (std::size_t j = 0; j < uav.targets().size(); ++j)
      out[uav.targets()[j]] = uav.beam(j, mu, p);
  }
  return out;
}

}  // namespace isac::beamforming
