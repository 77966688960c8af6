#include "engine/sweep/param_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

namespace isac::sweep {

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

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 1.57079632679489661923;

// Shortest text that reads back to the same double, and reads back as a
// float in TOML (500.0, not 500).
std::string format_real(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quote(std::string_view s) {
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

NumberRange at_least(double lo) {
  return {lo, kInf, false, false};
}
NumberRange above(double lo) {
  return {lo, kInf, true, false};
}
NumberRange closed(double lo, double hi) {
  return {lo, hi, false, false};
}

int as_int(const ParamValue& v) {
  return static_cast<int>(v.integer);
}

std::vector<int> as_counts(const ParamValue& v, int uavs) {
  if (v.kind == ParamValue::Kind::integer) return std::vector<int>(uavs, as_int(v));
  std::vector<int> out;
  for (const ParamValue& e : v.items) out.push_back(as_int(e));
  return out;
}

model::Vec3 as_vec3(const ParamValue& v) {
  return {v.items[0].real, v.items[1].real, v.items[2].real};
}

std::vector<model::Point2> as_points(const ParamValue& v) {
  std::vector<model::Point2> out;
  for (const ParamValue& e : v.items) out.push_back({e.items[0].real, e.items[1].real});
  return out;
}

ParamValue reals(std::initializer_list<double> xs) {
  std::vector<ParamValue> items;
  for (const double x : xs) items.push_back(ParamValue::of_real(x));
  return ParamValue::of_array(std::move(items));
}

ParamValue integers(std::initializer_list<std::int64_t> xs) {
  std::vector<ParamValue> items;
  for (const std::int64_t x : xs) items.push_back(ParamValue::of_integer(x));
  return ParamValue::of_array(std::move(items));
}

using Apply = void (*)(const ParamValue&, model::ScenarioParams&);

ParamKey count_key(std::string name, NumberRange range, std::int64_t def, std::string meaning,
                   Apply apply) {
  ParamKey k;
  k.name = std::move(name);
  k.shape = ParamShape::count;
  k.range = range;
  k.default_value = ParamValue::of_integer(def);
  k.meaning = std::move(meaning);
  k.apply = apply;
  return k;
}

ParamKey real_key(std::string name, NumberRange range, double def, std::string unit,
                  std::string meaning, Apply apply, Scale scale = Scale::linear) {
  ParamKey k;
  k.name = std::move(name);
  k.shape = ParamShape::real;
  k.scale = scale;
  k.range = range;
  k.default_value = ParamValue::of_real(def);
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  k.apply = apply;
  return k;
}

ParamKey shaped_key(std::string name, ParamShape shape, NumberRange range, ParamValue def,
                    std::string unit, std::string meaning, Apply apply) {
  ParamKey k;
  k.name = std::move(name);
  k.shape = shape;
  k.range = range;
  k.default_value = std::move(def);
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  k.apply = apply;
  return k;
}

std::vector<ParamKey> build_keys() {
  using P = model::ScenarioParams;
  using V = ParamValue;
  // Decibel inputs are limited so that their linear value stays a normal double.
  const NumberRange db = closed(-300, 300);
  std::vector<ParamKey> k;
  k.push_back(count_key("uavs", closed(1, 1000), 3, "number of UAVs U",
                        [](const V& v, P& p) { p.uavs = as_int(v); }));
  k.push_back(count_key("antennas", closed(1, 1024), 3,
                        "antennas per UAV M (ULA, half-wavelength spacing)",
                        [](const V& v, P& p) { p.antennas = as_int(v); }));
  k.push_back(shaped_key("users_per_uav", ParamShape::per_uav_counts, closed(1, 10000),
                         integers({3, 4, 5}), "", "users V_u of each UAV",
                         [](const V& v, P& p) { p.users_per_uav = as_counts(v, p.uavs); }));
  k.push_back(shaped_key("targets_per_uav", ParamShape::per_uav_counts, closed(1, 10000),
                         integers({2, 3, 4}), "", "targets K_u of each UAV",
                         [](const V& v, P& p) { p.targets_per_uav = as_counts(v, p.uavs); }));
  k.push_back(real_key("area_size", above(0), 500.0, "m", "side of the square area",
                       [](const V& v, P& p) { p.area_size = v.real; }));
  k.push_back(shaped_key("start", ParamShape::position, NumberRange{}, reals({0, 250, 150}), "m",
                         "start o_0 of every UAV", [](const V& v, P& p) { p.start = as_vec3(v); }));
  k.push_back(shaped_key("end", ParamShape::position, NumberRange{}, reals({500, 250, 150}), "m",
                         "end o_f of every UAV", [](const V& v, P& p) { p.end = as_vec3(v); }));
  k.push_back(real_key("horizon", above(0), 50.0, "s", "horizon T",
                       [](const V& v, P& p) { p.horizon = v.real; }));
  k.push_back(count_key("slots", closed(2, 1000000), 50, "slots N (slot length tau = T/N)",
                        [](const V& v, P& p) { p.slots = as_int(v); }));
  k.push_back(real_key("speed_min", at_least(0), 10.0, "m/s",
                       "least horizontal speed per slot (trajectory action range)",
                       [](const V& v, P& p) { p.speed_min = v.real; }));
  k.push_back(real_key("speed_max", above(0), 20.0, "m/s",
                       "greatest horizontal speed per slot (trajectory action range)",
                       [](const V& v, P& p) { p.speed_max = v.real; }));
  k.push_back(real_key("heading_max", {0, kHalfPi, true, false},
                       5.0 * 3.14159265358979323846 / 12.0, "rad",
                       "largest heading away from the direction start -> end (default 5 pi/12)",
                       [](const V& v, P& p) { p.heading_max = v.real; }));
  k.push_back(real_key("altitude_min", above(0), 150.0, "m", "lowest altitude H_min",
                       [](const V& v, P& p) { p.altitude_min = v.real; }));
  k.push_back(real_key("altitude_max", above(0), 200.0, "m", "highest altitude H_max",
                       [](const V& v, P& p) { p.altitude_max = v.real; }));
  k.push_back(real_key("speed_max_3d", above(0), 20.0, "m/s", "greatest 3D speed a_max (8e)",
                       [](const V& v, P& p) { p.speed_max_3d = v.real; }));
  k.push_back(real_key("separation_min", at_least(0), 5.0, "m",
                       "least UAV separation d_min (8h), slots 1..N-1",
                       [](const V& v, P& p) { p.separation_min = v.real; }));
  k.push_back(real_key(
      "alpha0_db", db, -70.0, "dB", "channel power gain alpha0 at 1 m",
      [](const V& v, P& p) { p.alpha0 = db_to_linear(v.real); }, Scale::decibel));
  k.push_back(real_key(
      "noise_dbm", db, -110.0, "dBm", "noise power sigma^2 (users and radar receivers)",
      [](const V& v, P& p) { p.noise_power = dbm_to_watts(v.real); }, Scale::dbm));
  k.push_back(real_key(
      "p_max_dbm", db, 30.0, "dBm", "per-UAV transmit power budget P_max",
      [](const V& v, P& p) { p.p_max = dbm_to_watts(v.real); }, Scale::dbm));
  k.push_back(real_key("los_c", above(0), 11.95, "", "LoS probability constant C",
                       [](const V& v, P& p) { p.los_c = v.real; }));
  k.push_back(real_key("los_d", above(0), 0.136, "", "LoS probability constant D",
                       [](const V& v, P& p) { p.los_d = v.real; }));
  k.push_back(real_key("kappa", at_least(0), 1.0, "", "NLoS echo scale kappa",
                       [](const V& v, P& p) { p.kappa = v.real; }));
  k.push_back(real_key(
      "rcs_dbsm", db, -17.0, "dBsm", "radar cross-section sigma_rcs",
      [](const V& v, P& p) { p.rcs = db_to_linear(v.real); }, Scale::decibel));
  k.push_back(real_key("crb_threshold", above(0), 1e-6, "rad^2",
                       "CRB threshold Gamma of every target",
                       [](const V& v, P& p) { p.crb_threshold = v.real; }));
  k.push_back(real_key("energy_budget", above(0), 44e3, "J",
                       "energy budget E_th of each UAV over the horizon",
                       [](const V& v, P& p) { p.energy_budget = v.real; }));
  {
    // The preset acts through the defaults of the energy constants below
    // (complete_point), so storing it changes nothing by itself.
    ParamKey preset;
    preset.name = "energy_preset";
    preset.shape = ParamShape::choice;
    preset.choices = {"paper", "zeng2019"};
    preset.default_value = ParamValue::of_string("paper");
    preset.meaning =
        "defaults of the energy constants: the paper's table, or zeng2019 (energy_c0 79.86, "
        "energy_c1 88.63, rotor_solidity 0.05, hover_velocity 4.03, the rest as the paper)";
    preset.apply = [](const V&, P&) {};
    k.push_back(std::move(preset));
  }
  k.push_back(real_key("energy_c0", above(0), 798.6, "W",
                       "flight power constant C0 (the (1 + 3V^2/U_tip^2) term, blade profile)",
                       [](const V& v, P& p) { p.energy.c0 = v.real; }));
  k.push_back(real_key("energy_c1", above(0), 88.6, "W",
                       "flight power constant C1 (the induced-power term)",
                       [](const V& v, P& p) { p.energy.c1 = v.real; }));
  k.push_back(real_key("energy_c2", at_least(0), 11.5, "W s/m",
                       "flight power constant C2 per m/s of climb or descent",
                       [](const V& v, P& p) { p.energy.c2 = v.real; }));
  k.push_back(real_key("rotor_tip_speed", above(0), 120.0, "m/s", "rotor tip speed U_tip",
                       [](const V& v, P& p) { p.energy.rotor_tip_speed = v.real; }));
  k.push_back(real_key("fuselage_drag_ratio", at_least(0), 0.6, "", "fuselage drag ratio psi0",
                       [](const V& v, P& p) { p.energy.fuselage_drag_ratio = v.real; }));
  k.push_back(real_key("rotor_solidity", above(0), 0.005, "", "rotor solidity r~",
                       [](const V& v, P& p) { p.energy.rotor_solidity = v.real; }));
  k.push_back(real_key("air_density", above(0), 1.226, "kg/m^3", "air density rho",
                       [](const V& v, P& p) { p.energy.air_density = v.real; }));
  k.push_back(real_key("rotor_disc_area", above(0), 0.503, "m^2", "rotor disc area G",
                       [](const V& v, P& p) { p.energy.rotor_disc_area = v.real; }));
  k.push_back(real_key("hover_velocity", above(0), 4.3, "m/s",
                       "mean rotor induced velocity a0 at hover",
                       [](const V& v, P& p) { p.energy.hover_velocity = v.real; }));
  k.push_back(count_key("replay_size", closed(1, 100000000), 1600, "DDPG replay buffer size",
                        [](const V& v, P& p) { p.replay_size = as_int(v); }));
  k.push_back(count_key("batch_size", closed(1, 1000000), 32, "DDPG batch size",
                        [](const V& v, P& p) { p.batch_size = as_int(v); }));
  k.push_back(count_key("bf_max_iterations", closed(1, 10000), 100,
                        "most fractional-programming iterations of one beamforming step (a cap: "
                        "on default realizations the FP meets bf_tolerance after 30-60)",
                        [](const V& v, P& p) { p.algorithm.bf_max_iterations = as_int(v); }));
  k.push_back(real_key("bf_tolerance", above(0), 1e-4, "",
                       "beamforming stops when the relative objective gain falls below this",
                       [](const V& v, P& p) { p.algorithm.bf_tolerance = v.real; }));
  {
    ParamKey comm;
    comm.name = "bf_comm_step";
    comm.shape = ParamShape::choice;
    comm.choices = {"conic", "closed_form"};
    comm.default_value = ParamValue::of_string("conic");
    comm.meaning =
        "the G-update of the communication step: the conic program, or its exact closed form";
    comm.apply = [](const V& v, P& p) {
      p.algorithm.bf_comm_step =
          v.text == "closed_form" ? model::CommStep::closed_form : model::CommStep::conic;
    };
    k.push_back(std::move(comm));
  }
  k.push_back(count_key("bcd_max_iterations", closed(1, 1000), 8,
                        "most beamforming/trajectory rounds of the BCD (proposed, a2c)",
                        [](const V& v, P& p) { p.algorithm.bcd_max_iterations = as_int(v); }));
  k.push_back(real_key("bcd_tolerance", above(0), 1e-3, "",
                       "the BCD stops when the relative objective gain falls below this",
                       [](const V& v, P& p) { p.algorithm.bcd_tolerance = v.real; }));
  k.push_back(count_key("rl_episodes", closed(1, 1000000), 100,
                        "training episodes of one trajectory step (DDPG or A2C)",
                        [](const V& v, P& p) { p.algorithm.rl_episodes = as_int(v); }));
  k.push_back(count_key("rl_hidden", closed(1, 4096), 64,
                        "width of each of the two hidden layers of the trajectory networks",
                        [](const V& v, P& p) { p.algorithm.rl_hidden = as_int(v); }));
  {
    std::vector<ParamValue> centres{reals({125, 125}), reals({250, 400}), reals({375, 125})};
    k.push_back(shaped_key("cluster_centres", ParamShape::centres, NumberRange{},
                           ParamValue::of_array(std::move(centres)), "m",
                           "centre c_u of the users and targets of each UAV",
                           [](const V& v, P& p) { p.cluster_centres = as_points(v); }));
  }
  k.push_back(real_key("user_radius", at_least(0), 50.0, "m",
                       "users of UAV u are uniform in this disc around c_u",
                       [](const V& v, P& p) { p.user_radius = v.real; }));
  k.push_back(real_key("target_radius", at_least(0), 100.0, "m",
                       "targets of UAV u are uniform in this disc around c_u",
                       [](const V& v, P& p) { p.target_radius = v.real; }));
  return k;
}

std::size_t key_index(std::string_view name) {
  return *find_scenario_key(name);
}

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
    add(problems, key, v, line, context + "must be finite, got " + format_real(x));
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
  for (const std::string& c : key.choices) options += (options.empty() ? "" : ", ") + quote(c);
  if (v.kind != ParamValue::Kind::string) {
    add(problems, key, v, line, context + "expected one of " + options + ", got " + describe(v));
    return std::nullopt;
  }
  if (std::find(key.choices.begin(), key.choices.end(), v.text) == key.choices.end()) {
    add(problems, key, v, line,
        context + "unknown value " + quote(v.text) + "; did you mean " +
            quote(closest_name(v.text, key.choices)) + "? (one of " + options + ")");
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

bool any_array(const std::vector<ParamValue>& items) {
  return std::any_of(items.begin(), items.end(),
                     [](const ParamValue& e) { return e.kind == ParamValue::Kind::array; });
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

std::string table_cell(std::string s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string type_text(const ParamKey& k) {
  switch (k.shape) {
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
  switch (k.shape) {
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

bool NumberRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  auto num = [](double x) {
    // Integral bounds print without ".0": they bound integers as well as reals.
    if (std::abs(x) < 1e15 && x == std::floor(x)) return std::to_string(static_cast<long long>(x));
    return format_real(x);
  };
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + num(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + num(hi);
  return "finite";
}

std::string to_toml_text(const ParamValue& v) {
  switch (v.kind) {
    case ParamValue::Kind::integer:
      return std::to_string(v.integer);
    case ParamValue::Kind::real:
      return format_real(v.real);
    case ParamValue::Kind::boolean:
      return v.boolean ? "true" : "false";
    case ParamValue::Kind::string:
      return quote(v.text);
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
    case ParamValue::Kind::string: {
      constexpr std::size_t kShown = 40;
      if (v.text.size() > kShown) return "a string (" + quote(v.text.substr(0, kShown)) + "...)";
      return "a string (" + quote(v.text) + ")";
    }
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

const std::vector<ParamKey>& scenario_keys() {
  static const std::vector<ParamKey> keys = build_keys();
  return keys;
}

std::optional<std::size_t> find_scenario_key(std::string_view name) {
  const auto& keys = scenario_keys();
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].name == name) return i;
  return std::nullopt;
}

double db_to_linear(double db) {
  return std::pow(10.0, db / 10.0);
}
double dbm_to_watts(double dbm) {
  return std::pow(10.0, (dbm - 30.0) / 10.0);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above_cell = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above_cell;
    }
  }
  return row[b.size()];
}

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

bool is_sweep(const ParamKey& key, const ParamValue& v) {
  if (v.kind != ParamValue::Kind::array) return false;
  switch (key.shape) {
    case ParamShape::count:
    case ParamShape::real:
    case ParamShape::choice:
      return true;
    case ParamShape::per_uav_counts:
    case ParamShape::position:
      return any_array(v.items);
    case ParamShape::centres:
      return std::any_of(v.items.begin(), v.items.end(), [](const ParamValue& e) {
        return e.kind == ParamValue::Kind::array && any_array(e.items);
      });
  }
  return false;
}

std::optional<ParamValue> check_value(const ParamKey& key, const ParamValue& v, int line,
                                      const std::string& context, std::vector<Problem>& problems) {
  switch (key.shape) {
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

std::optional<double> preset_value(std::string_view preset, std::string_view key) {
  if (preset != "zeng2019") return std::nullopt;  // "paper" is the registry's defaults
  if (key == "energy_c0") return 79.86;
  if (key == "energy_c1") return 88.63;
  if (key == "rotor_solidity") return 0.05;
  if (key == "hover_velocity") return 4.03;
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
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].shape == ParamShape::per_uav_counts && values[i].kind == ParamValue::Kind::integer)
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

void apply_json_params(const nlohmann::json& params, model::ScenarioParams& p,
                       const std::string& where) {
  if (!params.is_object())
    throw ParamError(where + ": params: expected an object, got " + describe(from_json(params)));
  const auto& keys = scenario_keys();
  std::vector<std::string> names;
  for (const ParamKey& k : keys) names.push_back(k.name);
  std::vector<Problem> problems;
  std::vector<std::optional<ParamValue>> given(keys.size());
  for (const auto& [name, json_value] : params.items()) {
    const auto index = find_scenario_key(name);
    if (!index) {
      if (name == "realizations" || name == "seed" || name == "algorithms")
        problems.push_back({0, name, "is a job-file setting, not a scenario parameter"});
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
    given[*index] = check_value(key, v, 0, "", problems);
  }
  if (!problems.empty()) {
    std::string message = where + ": " + problems.front().key + ": " + problems.front().message;
    if (problems.size() > 1)
      message += " (and " + std::to_string(problems.size() - 1) + " more problems)";
    throw ParamError(message);
  }
  const std::size_t preset_index = key_index("energy_preset");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (given[i]) {
      keys[i].apply(*given[i], p);
    } else if (given[preset_index]) {
      if (const auto v = preset_value(given[preset_index]->text, keys[i].name))
        keys[i].apply(ParamValue::of_real(*v), p);
    }
  }
}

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

}  // namespace isac::sweep
