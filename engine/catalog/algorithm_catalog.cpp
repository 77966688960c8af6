#include "engine/catalog/algorithm_catalog.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace isac::catalog {
namespace {

// Expected CPU seconds of a job on one core, as a product of power laws in
// the slots N, the users V and targets K served, and the antennas M, over
// the defaults (N = 50, V = 12, K = 9, M = 3), with the learners' share
// growing as their episodes x agents. The exponents are least-squares fits
// of bench_cost's measurements on two seeds (docs/performance.md, "Sweep
// cost model"); `fixed` is scaled by its arithmetic.
// `antenna_jump` is the factor for any M != 3: at M = 3 the sensing step's
// top eigenpair has a closed form, above it a refinement per trial.
struct Cost {
  double seconds;  // at the defaults
  double slots, users, targets, antenna_jump, antennas;
  bool learned;  // scales with rl_episodes x rl_agents
};

struct Entry {
  std::string_view name;
  int (*history_capacity)(const model::ScenarioParams&);
  Cost cost;
};

int one_entry(const model::ScenarioParams&) {
  return 1;
}
int fp_iterations(const model::ScenarioParams& p) {
  return p.algorithm.bf_max_iterations + 1;
}
// The start and every round (docs/model.md §6.4).
int bcd_rounds(const model::ScenarioParams& p) {
  return p.algorithm.bcd_max_iterations + 1;
}

constexpr std::array kAlgorithms{
    Entry{"fixed", one_entry, {1.1e-3, 1.0, 0.6, 0.4, 1.0, 2.0, false}},
    Entry{"bfwot", fp_iterations, {0.10, 1.0, 0.17, 0.65, 1.84, 1.46, false}},
    Entry{"twobf", one_entry, {1.37, 1.0, 0.22, 0.17, 1.0, 0.16, true}},
    Entry{"proposed", bcd_rounds, {4.3, 1.0, 0.7, 0.06, 1.16, 0.58, true}},
    Entry{"a2c", bcd_rounds, {2.3, 2.4, 0.5, 0.27, 1.36, 1.54, true}},
    Entry{"sca", bcd_rounds, {0.64, 1.15, 0.31, 0.55, 1.17, 1.44, false}},
};

const Entry& find(std::string_view name) {
  for (const Entry& e : kAlgorithms)
    if (e.name == name) return e;
  throw std::invalid_argument("unknown algorithm '" + std::string(name) + "'");
}

}  // namespace

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const Entry& e : kAlgorithms) names.emplace_back(e.name);
  return names;
}

int history_capacity(std::string_view algorithm, const model::ScenarioParams& p) {
  return find(algorithm).history_capacity(p);
}

double expected_cost(std::string_view algorithm, const model::ScenarioParams& p) {
  const Cost& c = find(algorithm).cost;
  const model::ScenarioParams defaults;
  const auto ratio = [](double x, double at_default) { return x / at_default; };
  const double learner = c.learned
                             ? ratio(p.algorithm.rl_episodes, defaults.algorithm.rl_episodes) *
                                   ratio(p.algorithm.rl_agents, defaults.algorithm.rl_agents)
                             : 1.0;
  return c.seconds * std::pow(ratio(p.slots, defaults.slots), c.slots) *
         std::pow(ratio(p.total_users(), defaults.total_users()), c.users) *
         std::pow(ratio(p.total_targets(), defaults.total_targets()), c.targets) *
         (p.antennas == defaults.antennas ? 1.0 : c.antenna_jump) *
         std::pow(ratio(p.antennas, defaults.antennas), c.antennas) * learner;
}

}  // namespace isac::catalog
