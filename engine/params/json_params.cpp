#include "engine/params/json_params.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "engine/params/closest_name.hpp"
#include "engine/params/param_key.hpp"
#include "engine/params/scenario_checks.hpp"
#include "engine/params/scenario_point.hpp"

namespace isac::params {

namespace {

constexpr std::size_t kListed = 20;  // problems spelt out; one line stays readable

[[noreturn]] void fail(const std::string& where, const std::vector<Problem>& problems) {
  std::string message = where + ": ";
  for (std::size_t i = 0; i < problems.size() && i < kListed; ++i)
    message += (i ? "; " : "") + key_text(problems[i].key) + ": " + problems[i].message;
  if (problems.size() > kListed)
    message += " (and " + std::to_string(problems.size() - kListed) + " more problems)";
  throw ParamError(message);
}

}  // namespace

model::ScenarioParams params_from_json(const nlohmann::json& params, const std::string& where,
                                       AcrossKeys across) {
  if (!params.is_object())
    throw ParamError(where + ": params: expected an object, got " + describe(from_json(params)));
  const auto& keys = scenario_keys();
  const std::vector<std::string> names = scenario_key_names();
  std::vector<Problem> problems;
  std::vector<std::optional<ParamValue>> checked(keys.size());
  for (const auto& [name, json_value] : params.items()) {
    const auto index = find_scenario_key(name);
    if (!index) {
      if (name == "realizations" || name == "seed" || name == "algorithms")
        problems.push_back({0, name, "is a job-file setting, not a scenario parameter"});
      else if (problems.size() >= kListed)  // not shown: spare the search
        problems.push_back({0, name, "unknown key"});
      else
        problems.push_back(
            {0, name, "unknown key; did you mean \"" + closest_name(name, names) + "\"?"});
      continue;
    }
    const ParamKey& key = keys[*index];
    const ParamValue v = from_json(json_value);
    if (is_sweep(key, v)) {
      problems.push_back({0, name, "a list of values is a sweep, which only job files take"});
      continue;
    }
    checked[*index] = check_value(key, v, 0, "", problems);
  }
  if (!problems.empty()) fail(where, problems);

  std::vector<const ParamValue*> given(keys.size(), nullptr);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (checked[i]) given[i] = &*checked[i];
  const model::ScenarioParams p = to_params(complete_point(given));
  if (across == AcrossKeys::skipped) return p;
  for (const Contradiction& c : contradictions(p)) {
    const std::string& at =
        blamed_key(c, [&](const std::string& k) { return given[key_index(k)] != nullptr; });
    problems.push_back({0, at, c.message});
  }
  if (!problems.empty()) fail(where, problems);
  return p;
}

}  // namespace isac::params
