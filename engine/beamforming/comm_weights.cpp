#include "engine/beamforming/comm_weights.hpp"

#include <algorithm>
#include <cmath>

namespace isac::beamforming {

CommWeights comm_weights(const SlotProblem& sp, const ScaledBeams& beams,
                         const Eigen::VectorXd& price) {
  const ReceivedPowers r = received_powers(sp, beams);
  CommWeights cw;
  cw.signal = r.signal;
  cw.chi = r.signal.cwiseQuotient(r.theta);
  cw.psi = ((Eigen::VectorXd::Ones(sp.users()) + cw.chi).cwiseProduct(r.signal))
               .cwiseSqrt()
               .cwiseQuotient(r.signal + r.theta);
  cw.cost = weighted_channel_grams(sp, cw.psi.cwiseAbs2());
  cw.budget = remaining_power(sensing_power(sp, beams));
  cw.price = price;
  return cw;
}

double comm_surrogate(const SlotProblem& sp, const CommWeights& cw,
                      const std::vector<model::CMatrix>& covariances) {
  double value = 0;
  for (int v = 0; v < sp.users(); ++v) {
    const int u = sp.user_uav[v];
    if (sp.frozen[u]) continue;
    const model::CMatrix& g = covariances[v];
    const double signal = std::max(0.0, model::hermitian_form(g, sp.channel[u].col(v)));
    value += 2 * cw.psi[v] * std::sqrt((1 + cw.chi[v]) * signal) - (cw.cost[u] * g).trace().real() -
             cw.price[u] * g.trace().real();
  }
  return value;
}

std::vector<int> active_users(const SlotProblem& sp) {
  std::vector<int> users;
  for (int v = 0; v < sp.users(); ++v)
    if (!sp.frozen[sp.user_uav[v]]) users.push_back(v);
  return users;
}

}  // namespace isac::beamforming
