#pragma once
// A value as read from a TOML or JSON document, before it is checked, and the
// texts made of it: TOML (results files, messages) and JSON (one point's keys).
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace isac::params {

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
// Shortest text that reads back to the same double, and reads back as a float
// in TOML (500.0, not 500).
std::string real_text(double x);
// A TOML/JSON string literal: quotes, backslashes and control characters escaped.
std::string quote_text(std::string_view s);
// `quote_text(s)`, cut to its first `kShownChars` characters (then "...") so
// that a message stays one readable line whatever the input holds.
std::string quote_short(std::string_view s);
inline constexpr std::size_t kShownChars = 40;
// A key's name as a message shows it: as written when it is short and has no
// control characters, else quoted and cut like a value (a NUL inside a key
// would otherwise end the message there).
std::string key_text(std::string_view name);
// What a message says about a value: `a float (2.5)`, `a string ("x")`.
std::string describe(const ParamValue& v);

ParamValue from_json(const nlohmann::json& j);
nlohmann::ordered_json to_json(const ParamValue& v);

}  // namespace isac::params
