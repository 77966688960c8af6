#pragma once
// One scenario key of a job file (docs/model.md §1): where its value lives in
// model::ScenarioParams, its unit and range, and what it means. The table of
// every key is data (scenario_keys.cpp); its defaults are those of
// model::ScenarioParams, read back in job-file units, so they are written once.
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/model/params.hpp"
#include "engine/params/param_value.hpp"

namespace isac::params {

// One problem of a job file or of JSON params; line 0 when unknown.
struct Problem {
  int line = 0;
  std::string key;
  std::string message;
};

struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double x) const;
  std::string describe() const;  // "> 0", ">= 1", "in (0, 1.5707963267948966]", "finite"
};

constexpr NumberRange at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false};
}
constexpr NumberRange above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true, false};
}
constexpr NumberRange closed(double lo, double hi) {
  return {lo, hi, false, false};
}

// The field of ScenarioParams a key sets; its type fixes the key's shape.
template <class T>
using FieldRef = T& (*)(model::ScenarioParams&);
using Field =
    std::variant<std::monostate,  // no field: energy_preset acts through defaults
                 FieldRef<int>, FieldRef<double>, FieldRef<std::vector<int>>, FieldRef<model::Vec3>,
                 FieldRef<std::vector<model::Point2>>, FieldRef<model::CommStep>>;

// `&member<&ScenarioParams::uavs>`, `&nested<&ScenarioParams::energy, &EnergyConstants::c0>`.
template <auto Member>
auto& member(model::ScenarioParams& p) {
  return p.*Member;
}
template <auto Group, auto Member>
auto& nested(model::ScenarioParams& p) {
  return (p.*Group).*Member;
}

enum class ParamShape {
  count,           // integer (an int field)
  real,            // number, an integer accepted (a double field)
  choice,          // one string of `choices` (an enum field, or none)
  per_uav_counts,  // [n_0, ..., n_{U-1}], or one integer meaning the same for every UAV
  position,        // [x, y, z]
  centres,         // [[x, y], ...], one per UAV
};

// How a number in the job file maps to its field: dB and dBm keys are stored linear.
enum class Scale { linear, decibel, dbm };

struct ParamKey {
  std::string name{};
  Field field{};
  Scale scale = Scale::linear;
  NumberRange range{};  // of the number, or of each entry
  // A choice key's strings; an enum field takes the value of the string's
  // index. A key without a field defaults to the first.
  std::vector<std::string> choices{};
  std::string unit{};
  std::string meaning{};
  ParamValue default_value{};  // read from model::ScenarioParams{}, in job-file units

  ParamShape shape() const;
  // Stores a checked value (see check_value), in linear units; a per-UAV
  // integer must already be one entry per UAV (complete_point).
  void apply(const ParamValue& checked, model::ScenarioParams& p) const;
  // The field's value in `p`, in job-file units (dB stays dB).
  ParamValue read(const model::ScenarioParams& p) const;
};

// Every scenario key, in the order the parameters are applied (energy_preset
// before the energy constants it provides defaults for).
const std::vector<ParamKey>& scenario_keys();
// Index into scenario_keys(), or nullopt.
std::optional<std::size_t> find_scenario_key(std::string_view name);
// Index of a key that exists (a programming error otherwise).
std::size_t key_index(std::string_view name);
std::vector<std::string> scenario_key_names();

double db_to_linear(double db);
double dbm_to_watts(double dbm);

// True when `v` is a list of values of `key` rather than one value.
bool is_sweep(const ParamKey& key, const ParamValue& v);

// Checks one (not swept) value of `key`. Returns its normal form (reals as
// reals, integers as integers), or nullopt after appending the problems; each
// message is prefixed by `context` (e.g. "sweep entry 2: "). Problems carry the
// line of the offending entry when known, else `line`.
std::optional<ParamValue> check_value(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context, std::vector<Problem>& problems);

// The Markdown table of docs/job-files.md: key, type, default, unit, range, meaning.
std::string key_table_markdown();

}  // namespace isac::params
