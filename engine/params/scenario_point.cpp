#include "engine/params/scenario_point.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "engine/params/param_key.hpp"

namespace isac::params {

namespace {

struct PresetValue {
  std::string_view key;
  double value;
};

// The rotary-wing constants of Zeng, Xu and Zhang (IEEE Trans. Wireless
// Commun., 2019) where they differ from the paper's table.
constexpr PresetValue kZeng2019[] = {
    {"energy_c0", 79.86},
    {"energy_c1", 88.63},
    {"rotor_solidity", 0.05},
    {"hover_velocity", 4.03},
};

}  // namespace

std::optional<double> preset_value(std::string_view preset, std::string_view key) {
  if (preset != "zeng2019") return std::nullopt;
  for (const PresetValue& v : kZeng2019)
    if (v.key == key) return v.value;
  return std::nullopt;
}

PointValues complete_point(const std::vector<const ParamValue*>& given) {
  const auto& keys = scenario_keys();
  const std::size_t preset_index = key_index("energy_preset");
  const std::string preset =
      given[preset_index] ? given[preset_index]->text : keys[preset_index].default_value.text;
  PointValues values(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (given[i]) {
      values[i] = *given[i];
    } else if (const auto v = preset_value(preset, keys[i].name)) {
      values[i] = ParamValue::of_real(*v);
    } else {
      values[i] = keys[i].default_value;
    }
  }
  const std::int64_t uavs = values[key_index("uavs")].integer;
  // Per-UAV keys not given take the layout for this many UAVs (the defaults
  // themselves at 3), so that `uavs = N` alone is a scenario.
  model::ScenarioParams layout;
  const int count = static_cast<int>(uavs);
  layout.uavs = count;
  layout.users_per_uav = model::default_users_per_uav(count);
  layout.targets_per_uav = model::default_targets_per_uav(count);
  layout.cluster_centres = model::default_cluster_centres(count);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const ParamShape shape = keys[i].shape();
    if (!given[i] && (shape == ParamShape::per_uav_counts || shape == ParamShape::centres))
      values[i] = keys[i].read(layout);
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].shape() == ParamShape::per_uav_counts &&
        values[i].kind == ParamValue::Kind::integer)
      values[i] = ParamValue::of_array(std::vector<ParamValue>(uavs, values[i]));
  }
  return values;
}

model::ScenarioParams to_params(const PointValues& values) {
  const auto& keys = scenario_keys();
  model::ScenarioParams p;
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i].apply(values[i], p);
  return p;
}

std::string to_json_text(const PointValues& values) {
  const auto& keys = scenario_keys();
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < keys.size(); ++i) j[keys[i].name] = to_json(values[i]);
  return j.dump();
}

}  // namespace isac::params
