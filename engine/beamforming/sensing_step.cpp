#include "engine/beamforming/sensing_step.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "engine/beamforming/monotone_root.hpp"
#include "engine/beamforming/top_eigenpair.hpp"
#include "engine/beamforming/warm_top_eigenpair.hpp"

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
// C = W + d I, for every target of one UAV. Everything lives in W's
// eigenbasis V, where C is diagonal: the multiplier search evaluates the
// power many times, and there each evaluation is one small eigen problem of
// D^-1/2 (V' Q_k V) D^-1/2. N is the antenna count when it is a small
// compile-time order (fixed-size Eigen types, no allocation), else Dynamic:
// with storage for MaxN on the stack up to order 8 (one instantiation for
// orders 5-8 keeps the compile time of a fixed size each), on the heap
// beyond.
template <int N, int MaxN = N>
class UavSensing {
 public:
  using Matrix = Eigen::Matrix<std::complex<double>, N, N, 0, MaxN, MaxN>;
  using Vector = Eigen::Matrix<std::complex<double>, N, 1, 0, MaxN, 1>;
  using RealVector = Eigen::Matrix<double, N, 1, 0, MaxN, 1>;

  UavSensing(const SlotProblem& sp, const SensingWeights& sw, int uav)
      : sp_(sp), eig_(Matrix(sw.cost[uav])) {
    const Matrix& v = eig_.eigenvectors();
    for (int k = 0; k < sp.targets(); ++k)
      if (sp.target_uav[k] == uav) {
        targets_.push_back(k);
        rotated_.push_back(v.adjoint() * Matrix(sp.fisher[k]) * v);
      }
    warm_.resize(targets_.size());
    has_warm_.assign(targets_.size(), 0);
    base_ = eig_.eigenvalues().cwiseMax(0.0) + RealVector::Constant(sp.antennas, sw.price[uav]);
    // A floor keeps C positive definite when W is singular (few users with
    // signal): among the minimizers it then picks the least power.
    floor_ = 1e-13 * (base_.maxCoeff() + 1.0);
  }

  const std::vector<int>& targets() const { return targets_; }

  // Power of target index j's beam for multiplier mu; the beam itself, in
  // the antenna basis, when `beam` is given.
  double power(std::size_t j, double mu, model::CMatrix* beam = nullptr) {
    const RealVector inv_root = (base_ + RealVector::Constant(base_.size(), mu))
                                    .cwiseMax(floor_)
                                    .cwiseSqrt()
                                    .cwiseInverse();
    const Matrix m = inv_root.asDiagonal() * rotated_[j] * inv_root.asDiagonal();
    double lambda = 0;
    Vector y;
    if (!top_pair(j, m, lambda, y)) {
      const Eigen::SelfAdjointEigenSolver<Matrix> top(m);
      const int n = sp_.antennas;
      lambda = top.eigenvalues()[n - 1];
      y = top.eigenvectors().col(n - 1);
      if constexpr (N != 3) {
        warm_[j] = y;
        has_warm_[j] = true;
      }
    }
    // x = C^-1/2 y in the eigenbasis; V is unitary, so its norm is the beam's.
    const Vector x = inv_root.cwiseProduct(y);
    const double need = sp_.need[targets_[j]];
    if (beam) {
      const Vector antenna = eig_.eigenvectors() * x;
      *beam = (need / lambda) * (antenna * antenna.adjoint());
    }
    return need * x.squaredNorm() / lambda;
  }

  // The closed form at order 3; above it, the last trial's pair of target
  // j refined to this m. False: decompose m in full.
  bool top_pair(std::size_t j, const Matrix& m, double& lambda, Vector& y) {
    if constexpr (N == 3) {
      TopEigenpair pair;
      if (!top_eigenpair3(m, pair)) return false;
      lambda = pair.value;
      y = pair.vector;
      return true;
    } else {
      if (has_warm_[j]) {
        y = warm_[j];
      } else {
        // A first trial starts from the column of m with the largest
        // diagonal entry, a few power steps closer to the top.
        Eigen::Index i = 0;
        m.diagonal().real().maxCoeff(&i);
        y = m.col(i);
        for (int step = 0; step < 3; ++step) y = m * y / y.norm();
        y /= y.norm();
      }
      if (!refine_top_eigenpair(m, y, lambda)) return false;
      has_warm_[j] = true;
      warm_[j] = y;
      return true;
    }
  }

  double total_power(double mu) {
    double total = 0;
    for (std::size_t j = 0; j < targets_.size(); ++j) total += power(j, mu);
    return total;
  }

 private:
  const SlotProblem& sp_;
  Eigen::SelfAdjointEigenSolver<Matrix> eig_;
  std::vector<int> targets_;
  std::vector<Matrix> rotated_;  // V' Q_k V per target
  // The search's trials are a deterministic sequence, so starting each from
  // the last one's vector keeps the step a function of its inputs.
  std::vector<Vector> warm_;
  std::vector<char> has_warm_;
  RealVector base_;
  double floor_ = 0;
};

template <int N, int MaxN = N>
void sensing_step_uavs(const SlotProblem& sp, const SensingWeights& sw,
                       std::vector<model::CMatrix>& out) {
  for (int u = 0; u < sp.uavs; ++u) {
    if (sp.frozen[u]) continue;
    UavSensing<N, MaxN> uav(sp, sw, u);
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
    for (std::size_t j = 0; j < uav.targets().size(); ++j) uav.power(j, mu, &out[uav.targets()[j]]);
  }
}

}  // namespace

std::vector<model::CMatrix> sensing_step_closed_form(const SlotProblem& sp,
                                                     const SensingWeights& sw,
                                                     const std::vector<model::CMatrix>& current) {
  std::vector<model::CMatrix> out = current;
  switch (sp.antennas) {
    case 2:
      sensing_step_uavs<2>(sp, sw, out);
      break;
    case 3:
      sensing_step_uavs<3>(sp, sw, out);
      break;
    case 4:
      sensing_step_uavs<4>(sp, sw, out);
      break;
    case 5:
    case 6:
    case 7:
    case 8:
      sensing_step_uavs<Eigen::Dynamic, 8>(sp, sw, out);
      break;
    default:
      sensing_step_uavs<Eigen::Dynamic>(sp, sw, out);
      break;
  }
  return out;
}

}  // namespace isac::beamforming
