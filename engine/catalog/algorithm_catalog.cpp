#include "engine/catalog/algorithm_catalog.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace isac::catalog {
namespace {

// Expected seconds of a job on one core of a two-thread sweep
// (docs/performance.md, "Cost per job"): the beamforming's share is
// antenna_scale() of it, the rest grows as M^exponent; both with the slots
// and the nodes served (scaled_size); a learner's share with its episodes
// and agents.
struct Cost {
  double beamforming_s;  // at the defaults
  double rest_s;         // trajectory step, scoring, ... at the defaults
  double rest_antenna_exponent;
  bool learned;  // rest_s scales with rl_episodes x rl_agents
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
    Entry{"fixed", one_entry, {0, 1.1e-3, 2, false}},
    Entry{"bfwot", fp_iterations, {0.2, 0, 0, false}},
    Entry{"twobf", one_entry, {0, 1.38, 0.15, true}},
    Entry{"proposed", bcd_rounds, {0.2, 4.6, 0.5, true}},
    Entry{"a2c", bcd_rounds, {3.0, 0.8, 0.4, true}},
    Entry{"sca", bcd_rounds, {0.25, 0.42, 1.0, false}},
};

// The beamforming's cost at M antennas over that at 3: its M x M
// eigendecompositions grow as about M^2.7, and M = 3 alone has the sensing
// step's closed-form eigenpair (half the time).
double antenna_scale(int antennas) {
  return antennas == 3 ? 1.0 : 2.0 * std::pow(antennas / 3.0, 2.7);
}

// Every algorithm's work grows with the slots and the users and targets
// served in each; the defaults (N = 50, 12 users, 9 targets) are 1.
double scaled_size(const model::ScenarioParams& p) {
  return (p.slots / 50.0) * ((p.total_users() + p.total_targets()) / 21.0);
}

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
  const model::AlgorithmSettings defaults;
  const double antennas = p.antennas / 3.0;
  const double learner =
      c.learned ? (static_cast<double>(p.algorithm.rl_episodes) / defaults.rl_episodes) *
                      (static_cast<double>(p.algorithm.rl_agents) / defaults.rl_agents)
                : 1.0;
  return scaled_size(p) * (c.beamforming_s * antenna_scale(p.antennas) +
                           c.rest_s * std::pow(antennas, c.rest_antenna_exponent) * learner);
}

}  // namespace isac::catalog
