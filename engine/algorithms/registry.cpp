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
  JobResult (*run)(const model::ScenarioParams&, const scenario::Realization&);
};

// One entry per name of catalog::algorithm_names() (a test checks both
// lists agree).
constexpr std::array kAlgorithms{
    Entry{"fixed", run_fixed},
    Entry{"bfwot", run_bfwot},
    Entry{"twobf", run_twobf},
    Entry{"proposed", run_proposed},
    Entry{"a2c", run_a2c},
    Entry{"sca", [](const model::ScenarioParams& p,
                    const scenario::Realization& r) { return run_sca(p, r); }},
};

}  // namespace

std::vector<std::string> runnable_algorithms() {
  std::vector<std::string> names;
  for (const Entry& e : kAlgorithms) names.emplace_back(e.name);
  return names;
}

JobResult run_algorithm(std::string_view algorithm, const model::ScenarioParams& p,
                        const scenario::Realization& r) {
  for (const Entry& e : kAlgorithms)
    if (e.name == algorithm) return e.run(p, r);
  throw std::invalid_argument("unknown algorithm '" + std::string(algorithm) + "'");
}

}  // namespace isac::algorithms
