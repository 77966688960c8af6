#include "engine/params/param_value.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace isac::params {

ParamValue ParamValue::of_integer(std::int64_t v) {
  ParamValue p;
  p.kind = Kind::integer;
  p.integer = v;
  return p;
}

ParamValue ParamValue::of_real(double v) {
  ParamValue p;
  p.kind = Kind::real;
  p.real = v;
  return p;
}

ParamValue ParamValue::of_string(std::string v) {
  ParamValue p;
  p.kind = Kind::string;
  p.text = std::move(v);
  return p;
}

ParamValue ParamValue::of_array(std::vector<ParamValue> v) {
  ParamValue p;
  p.kind = Kind::array;
  p.items = std::move(v);
  return p;
}

std::string real_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quote_text(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      static constexpr char kHex[] = "0123456789ABCDEF";
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string quote_short(std::string_view s) {
  if (s.size() <= kShownChars) return quote_text(s);
  // Cut at a character boundary: UTF-8 continuation bytes are 10xxxxxx.
  std::size_t cut = kShownChars;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return quote_text(s.substr(0, cut)) + "...";
}

std::string key_text(std::string_view name) {
  const bool plain = !name.empty() && name.size() <= kShownChars &&
                     std::none_of(name.begin(), name.end(), [](char c) {
                       const auto u = static_cast<unsigned char>(c);
                       return u < 0x20 || u == 0x7f || c == '"' || c == '\\';
                     });
  return plain ? std::string(name) : quote_short(name);
}

std::string to_toml_text(const ParamValue& v) {
  switch (v.kind) {
    case ParamValue::Kind::integer:
      return std::to_string(v.integer);
    case ParamValue::Kind::real:
      return real_text(v.real);
    case ParamValue::Kind::boolean:
      return v.boolean ? "true" : "false";
    case ParamValue::Kind::string:
      return quote_text(v.text);
    case ParamValue::Kind::array: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size(); ++i)
        s += (i ? ", " : "") + to_toml_text(v.items[i]);
      return s + "]";
    }
    case ParamValue::Kind::other:
      break;
  }
  return v.text;
}

std::string describe(const ParamValue& v) {
  switch (v.kind) {
    case ParamValue::Kind::integer:
      return "an integer (" + to_toml_text(v) + ")";
    case ParamValue::Kind::real:
      return "a float (" + to_toml_text(v) + ")";
    case ParamValue::Kind::boolean:
      return "a boolean (" + to_toml_text(v) + ")";
    case ParamValue::Kind::string:
      return "a string (" + quote_short(v.text) + ")";
    case ParamValue::Kind::array:
      if (v.items.empty()) return "an empty list";
      return "a list of " + std::to_string(v.items.size()) +
             (v.items.size() == 1 ? " entry" : " entries");
    case ParamValue::Kind::other:
      break;
  }
  return v.text;
}

ParamValue from_json(const nlohmann::json& j) {
  ParamValue v;
  switch (j.type()) {
    case nlohmann::json::value_t::number_integer:
      return ParamValue::of_integer(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: {
      const auto u = j.get<std::uint64_t>();
      if (u <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        return ParamValue::of_integer(static_cast<std::int64_t>(u));
      v.text = "an integer too large (" + std::to_string(u) + ")";
      return v;
    }
    case nlohmann::json::value_t::number_float:
      return ParamValue::of_real(j.get<double>());
    case nlohmann::json::value_t::boolean:
      v.kind = ParamValue::Kind::boolean;
      v.boolean = j.get<bool>();
      return v;
    case nlohmann::json::value_t::string:
      return ParamValue::of_string(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      std::vector<ParamValue> items;
      for (const auto& e : j) items.push_back(from_json(e));
      return ParamValue::of_array(std::move(items));
    }
    case nlohmann::json::value_t::object:
      v.text = "an object";
      return v;
    case nlohmann::json::value_t::null:
      v.text = "null";
      return v;
    default:
      v.text = "binary data";
      return v;
  }
}

nlohmann::ordered_json to_json(const ParamValue& v) {
  switch (v.kind) {
    case ParamValue::Kind::integer:
      return v.integer;
    case ParamValue::Kind::real:
      return v.real;
    case ParamValue::Kind::boolean:
      return v.boolean;
    case ParamValue::Kind::string:
      return v.text;
    case ParamValue::Kind::array: {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (const ParamValue& e : v.items) a.push_back(to_json(e));
      return a;
    }
    case ParamValue::Kind::other:
      break;
  }
  return nullptr;
}

}  // namespace isac::params
