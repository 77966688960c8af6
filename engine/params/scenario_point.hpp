#pragma once
// One point of a scenario: the value of every key, defaults and presets filled
// in, and the ScenarioParams and JSON text made of it. Job files (one point
// per combination of swept values) and `isac eval` both come through here.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/params.hpp"
#include "engine/params/param_value.hpp"

namespace isac::params {

// The value of every scenario key at one point, in scenario_keys() order.
using PointValues = std::vector<ParamValue>;

// Fills the keys not given (nullptr) with the value of the chosen
// energy_preset or else their default, and turns a per-UAV integer into one
// entry per UAV. `given` has one entry per scenario key, each checked.
PointValues complete_point(const std::vector<const ParamValue*>& given);
model::ScenarioParams to_params(const PointValues& values);
// One JSON object with every scenario key, in job-file units.
std::string to_json_text(const PointValues& values);

// The value energy_preset `preset` gives key `key`, or nullopt when the
// preset does not set that key ("paper" sets none: it is the defaults).
std::optional<double> preset_value(std::string_view preset, std::string_view key);

}  // namespace isac::params
