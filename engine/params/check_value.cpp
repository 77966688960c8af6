// Checking one value against its key: type, shape and range, with a message
// per problem that names the entry at fault.
#include <algorithm>
#include <cmath>

#include "engine/params/closest_name.hpp"
#include "engine/params/param_key.hpp"

namespace isac::params {

namespace {

std::string ordinal_context(const std::string& context, const char* what, std::size_t i) {
  return context + what + " " + std::to_string(i + 1) + ": ";
}

void add(std::vector<Problem>& problems, const ParamKey& key, const ParamValue& v, int line,
         std::string message) {
  problems.push_back({v.line > 0 ? v.line : line, key.name, std::move(message)});
}

bool is_number(const ParamValue& v) {
  return v.kind == ParamValue::Kind::integer || v.kind == ParamValue::Kind::real;
}

std::optional<ParamValue> check_count(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context, std::vector<Problem>& problems) {
  if (v.kind != ParamValue::Kind::integer) {
    add(problems, key, v, line, context + "expected an integer, got " + describe(v));
    return std::nullopt;
  }
  if (!key.range.contains(static_cast<double>(v.integer))) {
    add(problems, key, v, line,
        context + "must be " + key.range.describe() + ", got " + std::to_string(v.integer));
    return std::nullopt;
  }
  return ParamValue::of_integer(v.integer);
}

std::optional<ParamValue> check_real(const ParamKey& key, const NumberRange& range,
                                     const ParamValue& v, int line, const std::string& context,
                                     std::vector<Problem>& problems) {
  if (!is_number(v)) {
    add(problems, key, v, line, context + "expected a number, got " + describe(v));
    return std::nullopt;
  }
  const double x = v.kind == ParamValue::Kind::integer ? static_cast<double>(v.integer) : v.real;
  if (!std::isfinite(x)) {
    add(problems, key, v, line, context + "must be finite, got " + real_text(x));
    return std::nullopt;
  }
  if (!range.contains(x)) {
    add(problems, key, v, line,
        context + "must be " + range.describe() + ", got " + to_toml_text(v));
    return std::nullopt;
  }
  return ParamValue::of_real(x);
}

std::optional<ParamValue> check_choice(const ParamKey& key, const ParamValue& v, int line,
                                       const std::string& context, std::vector<Problem>& problems) {
  std::string options;
  for (const std::string& c : key.choices) options += (options.empty() ? "" : ", ") + quote_text(c);
  if (v.kind != ParamValue::Kind::string) {
    add(problems, key, v, line, context + "expected one of " + options + ", got " + describe(v));
    return std::nullopt;
  }
  if (std::find(key.choices.begin(), key.choices.end(), v.text) == key.choices.end()) {
    add(problems, key, v, line,
        context + "unknown value " + quote_short(v.text) + "; did you mean " +
            quote_text(closest_name(v.text, key.choices)) + "? (one of " + options + ")");
    return std::nullopt;
  }
  return ParamValue::of_string(v.text);
}

std::optional<ParamValue> check_counts(const ParamKey& key, const ParamValue& v, int line,
                                       const std::string& context, std::vector<Problem>& problems) {
  if (v.kind == ParamValue::Kind::integer) return check_count(key, v, line, context, problems);
  if (v.kind != ParamValue::Kind::array) {
    add(problems, key, v, line,
        context + "expected a list of integers (one per UAV) or one integer, got " + describe(v));
    return std::nullopt;
  }
  if (v.items.empty()) {
    add(problems, key, v, line, context + "expected one integer per UAV, got an empty list");
    return std::nullopt;
  }
  std::vector<ParamValue> out;
  bool ok = true;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    const auto e =
        check_count(key, v.items[i], line, ordinal_context(context, "entry", i), problems);
    ok = ok && e.has_value();
    if (e) out.push_back(*e);
  }
  if (!ok) return std::nullopt;
  return ParamValue::of_array(std::move(out));
}

// A list of exactly `names.size()` finite numbers, e.g. [x, y, z].
std::optional<ParamValue> check_tuple(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context,
                                      const std::vector<std::string>& names,
                                      std::vector<Problem>& problems) {
  std::string form = "[";
  for (std::size_t i = 0; i < names.size(); ++i) form += (i ? ", " : "") + names[i];
  form += "]";
  if (v.kind != ParamValue::Kind::array || v.items.size() != names.size()) {
    add(problems, key, v, line, context + "expected " + form + ", got " + describe(v));
    return std::nullopt;
  }
  std::vector<ParamValue> out;
  bool ok = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto e =
        check_real(key, NumberRange{}, v.items[i], line, context + names[i] + ": ", problems);
    ok = ok && e.has_value();
    if (e) out.push_back(*e);
  }
  if (!ok) return std::nullopt;
  return ParamValue::of_array(std::move(out));
}

std::optional<ParamValue> check_centres(const ParamKey& key, const ParamValue& v, int line,
                                        const std::string& context,
                                        std::vector<Problem>& problems) {
  if (v.kind != ParamValue::Kind::array || v.items.empty()) {
    add(problems, key, v, line,
        context + "expected a list of [x, y], one per UAV, got " + describe(v));
    return std::nullopt;
  }
  std::vector<ParamValue> out;
  bool ok = true;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    const auto e = check_tuple(key, v.items[i], line, ordinal_context(context, "centre", i),
                               {"x", "y"}, problems);
    ok = ok && e.has_value();
    if (e) out.push_back(*e);
  }
  if (!ok) return std::nullopt;
  return ParamValue::of_array(std::move(out));
}

}  // namespace

std::optional<ParamValue> check_value(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context, std::vector<Problem>& problems) {
  switch (key.shape()) {
    case ParamShape::count:
      return check_count(key, v, line, context, problems);
    case ParamShape::real:
      return check_real(key, key.range, v, line, context, problems);
    case ParamShape::choice:
      return check_choice(key, v, line, context, problems);
    case ParamShape::per_uav_counts:
      return check_counts(key, v, line, context, problems);
    case ParamShape::position:
      return check_tuple(key, v, line, context, {"x", "y", "z"}, problems);
    case ParamShape::centres:
      return check_centres(key, v, line, context, problems);
  }
  return std::nullopt;
}

}  // namespace isac::params
