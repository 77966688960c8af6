#include "engine/algorithms/registry.hpp"

#include <array>
#include <stdexcept>

#include "engine/algorithms/bfwot.hpp"
#include "engine/algorithms/fixed.hpp"
#include "engine/algorithms/learned_bcd.hpp"
#include "engine/algorithms/sca.hpp"
#include "engine/algorithms/twobf.hpp"

namespace isac::algorithms {

namespace {

struct Entry {
  std::string_view name;
  int (*history_capacity)(const model::ScenarioParams&);
  JobResult (*run)(const model::ScenarioParams&, const scenario::Realization&);
  // Seconds per job at the defaults on one core (docs/performance.md: sweep
  // throughput, beamforming, proposed sweep), scaled by scaled_size().
  double seconds_at_defaults;
  bool learned;  // scales with the training episodes too
};

constexpr std::array kAlgorithms{
    Entry{"fixed", [](const model::ScenarioParams&) { return 1; }, run_fixed, 1.1e-3, false},
    Entry{"bfwot", [](const model::ScenarioParams& p) { return p.algorithm.bf_max_iterations + 1; },
          run_bfwot, 0.75, false},
    Entry{"twobf", [](const model::ScenarioParams&) { return 1; }, run_twobf, 1.3, true},
    Entry{"proposed", bcd_history_capacity, run_proposed, 6.3, true},
    Entry{"a2c", bcd_history_capacity, run_a2c, 4.0, true},
    Entry{"sca", bcd_history_capacity,
          [](const model::ScenarioParams& p, const scenario::Realization& r) {
            return run_sca(p, r);
          },
          4.5, false},
};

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
  const Entry& e = find(algorithm);
  const double episodes = e.learned ? p.algorithm.rl_episodes / 40.0 : 1.0;
  return e.seconds_at_defaults * scaled_size(p) * episodes;
}

JobResult run_algorithm(std::string_view algorithm, const model::ScenarioParams& p,
                        const scenario::Realization& r) {
  return find(algorithm).run(p, r);
}

}  // namespace isac::algorithms
