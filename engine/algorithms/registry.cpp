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
};

constexpr std::array kAlgorithms{
    Entry{"fixed", [](const model::ScenarioParams&) { return 1; }, run_fixed},
    Entry{"bfwot", [](const model::ScenarioParams& p) { return p.algorithm.bf_max_iterations + 1; },
          run_bfwot},
    Entry{"twobf", [](const model::ScenarioParams&) { return 1; }, run_twobf},
    Entry{"proposed", bcd_history_capacity, run_proposed},
    Entry{"a2c", bcd_history_capacity, run_a2c},
    Entry{"sca", bcd_history_capacity,
          [](const model::ScenarioParams& p, const scenario::Realization& r) {
            return run_sca(p, r);
          }},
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

JobResult run_algorithm(std::string_view algorithm, const model::ScenarioParams& p,
                        const scenario::Realization& r) {
  return find(algorithm).run(p, r);
}

}  // namespace isac::algorithms
