#pragma once
// Checks across keys: settings each valid alone that together describe no
// scenario the model can fly (docs/job-files.md, "Checks across keys"). Job
// files run them at every expanded point, `isac eval` on its one point.
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/params.hpp"

namespace isac::params {

// One contradiction. `keys` are the keys involved, the one most naturally at
// fault first; it is reported at the first of them the input gives.
struct Contradiction {
  std::string id;  // the same rule broken at several points has one id
  std::vector<std::string> keys;
  std::string message;
};

std::vector<Contradiction> contradictions(const model::ScenarioParams& p);

// The key a contradiction is reported at: the first of c.keys that
// `given(key)` says the input gives, else the first of c.keys.
template <class Given>
const std::string& blamed_key(const Contradiction& c, Given given) {
  for (const std::string& k : c.keys)
    if (given(k)) return k;
  return c.keys.front();
}

}  // namespace isac::params
