// The key table of docs/job-files.md, generated from the key table itself
// (`isac validate --keys`); a test keeps the document equal to it.
#include "engine/params/param_key.hpp"

namespace isac::params {

namespace {

std::string table_cell(std::string s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string type_text(const ParamKey& k) {
  switch (k.shape()) {
    case ParamShape::count:
      return "integer";
    case ParamShape::real:
      return "number";
    case ParamShape::choice:
      return "string";
    case ParamShape::per_uav_counts:
      return "[integer, ...] or integer";
    case ParamShape::position:
      return "[x, y, z]";
    case ParamShape::centres:
      return "[[x, y], ...]";
  }
  return "";
}

std::string range_text(const ParamKey& k) {
  switch (k.shape()) {
    case ParamShape::count:
    case ParamShape::real:
      return k.range.describe();
    case ParamShape::choice: {
      std::string s = "one of ";
      for (std::size_t i = 0; i < k.choices.size(); ++i) s += (i ? ", " : "") + k.choices[i];
      return s;
    }
    case ParamShape::per_uav_counts:
      return "one entry per UAV, each " + k.range.describe() +
             "; one integer means the same for every UAV";
    case ParamShape::position:
      return "finite; altitude in [altitude_min, altitude_max]";
    case ParamShape::centres:
      return "one per UAV, inside [0, area_size]^2";
  }
  return "";
}

}  // namespace

std::string key_table_markdown() {
  std::string s =
      "| key | type | default | unit | range | meaning |\n"
      "|---|---|---|---|---|---|\n";
  for (const ParamKey& k : scenario_keys()) {
    s += "| `" + k.name + "` | " + type_text(k) + " | `" + to_toml_text(k.default_value) + "` | " +
         table_cell(k.unit) + " | " + table_cell(range_text(k)) + " | " + table_cell(k.meaning) +
         " |\n";
  }
  return s;
}

}  // namespace isac::params
