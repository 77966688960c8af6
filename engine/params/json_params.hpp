#pragma once
// Scenario parameters given as a JSON object of job-file keys (`isac eval`):
// the same keys, ranges, presets and checks across keys as a job file, one
// point and no sweeps.
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "engine/model/params.hpp"

namespace isac::params {

// Bad scenario parameters in JSON input: one line naming the key.
class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Which checks across keys apply: all of a job file's point, or none (an
// input that gives its sizes and positions explicitly, as `isac eval` does,
// flies no straight line and draws no clusters, so those rules do not
// concern it; it checks its arrays against the keys itself).
enum class AcrossKeys { checked, skipped };

// The scenario of a JSON object of job-file keys, the others at their
// defaults, after the same checks as a job file's point (each value, then
// across keys unless skipped). Throws ParamError whose what() is one line
// `WHERE: key: message; key: message; ...` listing every problem (the first
// 20, then how many more).
model::ScenarioParams params_from_json(const nlohmann::json& params, const std::string& where,
                                       AcrossKeys across = AcrossKeys::checked);

}  // namespace isac::params
