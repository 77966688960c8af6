#pragma once
// The registry of every scenario key of a job file (docs/model.md §1): its
// shape, default, unit, range and how it lands in model::ScenarioParams. It
// knows nothing of TOML, so `isac eval` applies the same keys to JSON input
// with the same ranges and messages.
#include <cstdint>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/params.hpp"

namespace isac::sweep {

// A value as read from a TOML or JSON document, before it is checked.
struct ParamValue {
  enum class Kind { integer, real, boolean, string, array, other };
  Kind kind = Kind::other;
  std::int64_t integer = 0;
  double real = 0.0;
  bool boolean = false;
  std::string text;               // a string's value; for `other`, what it is ("a table")
  std::vector<ParamValue> items;  // an array's entries
  int line = 0;                   // source line, 0 where the format has none (JSON)

  static ParamValue of_integer(std::int64_t v);
  static ParamValue of_real(double v);
  static ParamValue of_string(std::string v);
  static ParamValue of_array(std::vector<ParamValue> v);
};

// TOML text of a value: 3, 1e-06, 500.0, "paper", [3, 4, 5].
std::string to_toml_text(const ParamValue& v);
// What a message says about a value: `a float (2.5)`, `a string ("x")`.
std::string describe(const ParamValue& v);
ParamValue from_json(const nlohmann::json& j);

// One problem of a job file or of JSON params; line 0 when unknown.
struct Problem {
  int line = 0;
  std::string key;
  std::string message;
};

// Bad scenario parameters in JSON input (`isac eval`): one line naming the key.
class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double x) const;
  std::string describe() const;  // "> 0", ">= 1", "in (0, 1.5707963267948966]", "finite"
};

enum class ParamShape {
  count,           // integer
  real,            // number (an integer is accepted)
  choice,          // one string of `choices`
  per_uav_counts,  // [n_0, ..., n_{U-1}], or one integer meaning the same for every UAV
  position,        // [x, y, z]
  centres,         // [[x, y], ...], one per UAV
};

enum class Scale { linear, decibel, dbm };

struct ParamKey {
  std::string name;
  ParamShape shape = ParamShape::real;
  Scale scale = Scale::linear;
  NumberRange range;  // of the number, or of each entry
  std::vector<std::string> choices;
  ParamValue default_value;  // in job-file units (dB stays dB)
  std::string unit;
  std::string meaning;
  // Stores a checked value (see check_value) into the parameters, in linear units.
  void (*apply)(const ParamValue& checked, model::ScenarioParams& p) = nullptr;
};

// Every scenario key, in the order the parameters are applied (energy_preset
// before the energy constants it provides defaults for).
const std::vector<ParamKey>& scenario_keys();
// Index into scenario_keys(), or nullopt.
std::optional<std::size_t> find_scenario_key(std::string_view name);

double db_to_linear(double db);
double dbm_to_watts(double dbm);

// The candidate closest to `name` in edit distance (ties: the first).
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);
std::size_t edit_distance(std::string_view a, std::string_view b);

// True when `v` is a list of values of `key` rather than one value.
bool is_sweep(const ParamKey& key, const ParamValue& v);

// Checks one (not swept) value of `key`. Returns its normal form (reals as
// reals, integers as integers), or nullopt after appending the problems; each
// message is prefixed by `context` (e.g. "sweep entry 2: "). Problems carry the
// line of the offending entry when known, else `line`.
std::optional<ParamValue> check_value(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context, std::vector<Problem>& problems);

// The value of every scenario key at one point, in scenario_keys() order.
using PointValues = std::vector<ParamValue>;

// Fills the keys not given (nullptr) with their defaults, the energy constants
// with the values of the chosen energy_preset, and turns a per-UAV integer into
// one entry per UAV. `given` has one entry per scenario key.
PointValues complete_point(const std::vector<const ParamValue*>& given);
model::ScenarioParams to_params(const PointValues& values);
// One JSON object with every scenario key, in job-file units.
std::string to_json_text(const PointValues& values);

// The value energy_preset `preset` gives key `key`, or nullopt when the
// preset does not set that key.
std::optional<double> preset_value(std::string_view preset, std::string_view key);

// Applies the scenario keys of a JSON object onto `p` (keys not given keep
// their value in `p`). Sweeps are not allowed. Throws ParamError whose what()
// is one line `WHERE: key: message` (the first problem, and how many more).
void apply_json_params(const nlohmann::json& params, model::ScenarioParams& p,
                       const std::string& where);

// The Markdown table of docs/job-files.md: key, type, default, unit, range, meaning.
std::string key_table_markdown();

}  // namespace isac::sweep
