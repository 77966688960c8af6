#include "engine/io/eval_json.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "engine/io/bounded_input.hpp"
#include "engine/model/energy.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"
#include "engine/params/closest_name.hpp"
#include "engine/params/json_params.hpp"
#include "engine/params/param_value.hpp"

namespace isac::io {

namespace {

using model::CMatrix;
using model::CVector;
using nlohmann::json;

// Walks the input, checking shapes as it goes; every failure names the path
// of the offending element, e.g. `nlos_user[1][4][2]`.
class Reader {
 public:
  Reader(const json& root, std::string where) : root_(root), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw EvalInputError(where_ + ": " + key + ": " + message);
  }

  const json& required(const char* key) const {
    if (!root_.contains(key)) fail(key, "missing (required by the eval contract)");
    return root_.at(key);
  }

  const json& array(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, "expected an array, got " + type_of(j));
    return j;
  }

  const json& array_of(const json& j, const std::string& key, std::size_t n,
                       const std::string& what) const {
    array(j, key);
    if (j.size() != n)
      fail(key, "expected " + std::to_string(n) + " entries (" + what + "), got " +
                    std::to_string(j.size()));
    return j;
  }

  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number, got " + type_of(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(key, "must be finite");
    return x;
  }

  // A position in metres, small enough for the model's distances and gains.
  double coordinate(const json& j, const std::string& key) const {
    const double x = number(j, key);
    if (std::abs(x) > kMaxEvalCoordinate)
      fail(key, "coordinates must be within +-1e9 m (double precision overflows beyond)");
    return x;
  }

  model::cdouble complex(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 2) fail(key, "expected a complex number [re, im]");
    return {number(j[0], key + "[0]"), number(j[1], key + "[1]")};
  }

  CVector cvector(const json& j, const std::string& key, std::size_t m) const {
    array_of(j, key, m, "one per antenna");
    CVector v(m);
    for (std::size_t i = 0; i < m; ++i) v[i] = complex(j[i], key + idx(i));
    return v;
  }

  CMatrix cmatrix(const json& j, const std::string& key, std::size_t m) const {
    array_of(j, key, m, "M rows");
    CMatrix a(m, m);
    for (std::size_t i = 0; i < m; ++i) {
      const std::string row = key + idx(i);
      array_of(j[i], row, m, "M columns");
      for (std::size_t c = 0; c < m; ++c) a(i, c) = complex(j[i][c], row + idx(c));
    }
    return a;
  }

  // Appended in place: `"[" + std::to_string(i)` trips GCC 12's false
  // -Wrestrict warning on a temporary's memcpy.
  static std::string idx(std::size_t i) {
    std::string out = std::to_string(i);
    out.insert(out.begin(), '[');
    out.push_back(']');
    return out;
  }

  static std::string type_of(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
  }

  const std::string& where() const { return where_; }

 private:
  const json& root_;
  std::string where_;
};

// Where and why a parse failed, from nlohmann's SAX interface, which reports
// the position of every error (json::parse loses it for out-of-range numbers).
struct ErrorPosition final : nlohmann::json_sax<json> {
  std::size_t byte = 0;
  std::string message = "unreadable";

  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    byte = position;
    message = e.what();
    // Keep nlohmann's own words, without its exception id.
    const auto syntax = message.find("syntax error");
    if (syntax != std::string::npos) {
      message = message.substr(syntax);
    } else if (const auto id_end = message.find("] "); id_end != std::string::npos) {
      message = message.substr(id_end + 2);
    }
    // The last token read is quoted in the message: a long one is cut.
    constexpr std::size_t kShown = 160;
    if (message.size() > kShown) message = message.substr(0, kShown) + "...";
    return false;
  }
};

// M is the length of the first beam or fading vector present.
std::size_t antenna_count(const Reader& r, const json& in) {
  for (const char* key : {"g", "nlos_echo", "isens"}) {
    const json& j = in.contains(key) ? in.at(key) : json();
    if (j.is_array() && !j.empty() && j[0].is_array()) return j[0].size();
  }
  const json& nu = in.contains("nlos_user") ? in.at("nlos_user") : json();
  if (nu.is_array() && !nu.empty() && nu[0].is_array() && !nu[0].empty() && nu[0][0].is_array())
    return nu[0][0].size();
  r.fail("g", "cannot tell the antenna count M: no beams or fading given");
}

}  // namespace

std::string read_eval_input(const std::string& file) {
  if (file == "-") return read_at_most(std::cin, kMaxEvalInputBytes, "<stdin>", "isac eval");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw EvalInputError(file + ": cannot read: is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw EvalInputError(file + ": cannot open");
  std::string text = read_at_most(in, kMaxEvalInputBytes, file, "isac eval");
  if (in.bad()) throw EvalInputError(file + ": cannot read");
  return text;
}

nlohmann::json parse_json_text(const std::string& text, const std::string& where) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    // A syntax error or a number out of range (1e400): read the text again
    // to learn where, since only parse errors carry a position.
    ErrorPosition at;
    json::sax_parse(text, &at);
    // nlohmann reports a byte offset; people look for a line and column.
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < at.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw EvalInputError(where + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": invalid JSON: " + at.message);
  }
}

nlohmann::json evaluate_json(const nlohmann::json& in, const std::string& where) {
  const Reader r(in, where);
  if (!in.is_object()) r.fail("(top level)", "expected a JSON object, got " + Reader::type_of(in));
  static const char* const kKeys[] = {"params",  "uavs",       "users",     "user_uav",
                                      "targets", "target_uav", "nlos_user", "nlos_echo",
                                      "g",       "isens",      "trajectory"};
  for (const auto& [key, value] : in.items()) {
    std::vector<std::string> names(std::begin(kKeys), std::end(kKeys));
    if (std::find(names.begin(), names.end(), key) == names.end())
      r.fail(params::key_text(key),
             "unknown key (did you mean '" + params::closest_name(key, names) + "'?)");
  }

  model::ScenarioParams p;
  if (in.contains("params")) {
    if (!in.at("params").is_object()) r.fail("params", "expected an object of job-file keys");
    try {
      // The UAV count is the arrays' unless params says otherwise (then it
      // must agree, below), so that a per-UAV integer expands to it.
      json given = in.at("params");
      if (!given.contains("uavs") && in.contains("uavs") && in.at("uavs").is_array() &&
          !in.at("uavs").empty() && in.at("uavs").size() <= 1000)
        given["uavs"] = in.at("uavs").size();
      p = params::params_from_json(given, where, params::AcrossKeys::skipped);
    } catch (const params::ParamError& e) {
      throw EvalInputError(e.what());
    }
  }

  const json& uavs_j = r.array(r.required("uavs"), "uavs");
  const std::size_t U = uavs_j.size();
  if (U == 0) r.fail("uavs", "needs at least one UAV");
  if (in.contains("params") && in.at("params").contains("uavs") && p.uavs != static_cast<int>(U))
    r.fail("params.uavs",
           "says " + std::to_string(p.uavs) + " but `uavs` lists " + std::to_string(U));
  std::vector<model::Vec3> uavs(U);
  for (std::size_t u = 0; u < U; ++u) {
    const std::string key = "uavs" + Reader::idx(u);
    r.array_of(uavs_j[u], key, 3, "x, y, H");
    uavs[u] = {r.coordinate(uavs_j[u][0], key), r.coordinate(uavs_j[u][1], key),
               r.coordinate(uavs_j[u][2], key)};
    if (!(uavs[u].z > 0)) r.fail(key, "altitude H must be > 0");
  }

  model::GroundNodes nodes;
  const auto read_ground = [&](const char* pos_key, const char* owner_key,
                               std::vector<model::Point2>& pos, std::vector<int>& owner) {
    const json& pj = r.array(r.required(pos_key), pos_key);
    const json& oj = r.array_of(r.required(owner_key), owner_key, pj.size(),
                                std::string("one per entry of ") + pos_key);
    for (std::size_t i = 0; i < pj.size(); ++i) {
      const std::string key = pos_key + Reader::idx(i);
      r.array_of(pj[i], key, 2, "x, y");
      pos.push_back({r.coordinate(pj[i][0], key), r.coordinate(pj[i][1], key)});
      const std::string okey = owner_key + Reader::idx(i);
      if (!oj[i].is_number_integer()) r.fail(okey, "expected a UAV index (integer)");
      const auto o = oj[i].get<long long>();
      if (o < 0 || o >= static_cast<long long>(U))
        r.fail(okey,
               "UAV index " + std::to_string(o) + " out of range 0.." + std::to_string(U - 1));
      owner.push_back(static_cast<int>(o));
    }
  };
  read_ground("users", "user_uav", nodes.users, nodes.user_uav);
  read_ground("targets", "target_uav", nodes.targets, nodes.target_uav);
  const std::size_t V = nodes.users.size(), K = nodes.targets.size();
  // Per-UAV counts given in params must be those of the arrays.
  const auto check_counts = [&](const char* key, const std::vector<int>& owner,
                                const std::vector<int>& counts) {
    if (!in.contains("params") || !in.at("params").contains(key)) return;
    std::vector<int> actual(U, 0);
    for (int o : owner) ++actual[static_cast<std::size_t>(o)];
    if (counts != actual) {
      std::string listed;
      for (int c : actual) listed += (listed.empty() ? "" : ", ") + std::to_string(c);
      r.fail(std::string("params.") + key,
             "does not match the arrays, which give [" + listed + "]");
    }
  };
  check_counts("users_per_uav", nodes.user_uav, p.users_per_uav);
  check_counts("targets_per_uav", nodes.target_uav, p.targets_per_uav);

  const std::size_t M = antenna_count(r, in);
  if (M == 0) r.fail("g", "antenna count M must be >= 1");
  if (in.contains("params") && in.at("params").contains("antennas") &&
      p.antennas != static_cast<int>(M))
    r.fail("params.antennas",
           "says " + std::to_string(p.antennas) + " but the arrays have M = " + std::to_string(M));

  model::SlotFading fading;
  const json& nu = r.array_of(r.required("nlos_user"), "nlos_user", U, "one per UAV");
  fading.nlos_user.resize(U);
  for (std::size_t u = 0; u < U; ++u) {
    const std::string key = "nlos_user" + Reader::idx(u);
    r.array_of(nu[u], key, V, "one per user");
    fading.nlos_user[u].resize(M, V);
    for (std::size_t v = 0; v < V; ++v)
      fading.nlos_user[u].col(v) = r.cvector(nu[u][v], key + Reader::idx(v), M);
  }
  const json& ne = r.array_of(r.required("nlos_echo"), "nlos_echo", K, "one per target");
  for (std::size_t k = 0; k < K; ++k)
    fading.nlos_echo.push_back(r.cmatrix(ne[k], "nlos_echo" + Reader::idx(k), M));

  model::SlotBeams beams;
  const json& gj = r.array_of(r.required("g"), "g", V, "one per user");
  beams.user.resize(M, V);
  for (std::size_t v = 0; v < V; ++v) beams.user.col(v) = r.cvector(gj[v], "g" + Reader::idx(v), M);
  const json& ij = r.array_of(r.required("isens"), "isens", K, "one per target");
  for (std::size_t k = 0; k < K; ++k)
    beams.target.push_back(r.cmatrix(ij[k], "isens" + Reader::idx(k), M));

  const model::SlotChannels ch =
      model::slot_channels(uavs, nodes, fading, model::link_constants(p));
  const model::SlotMetrics m =
      model::evaluate_slot(ch, beams, nodes, static_cast<int>(U), p.noise_power, p.slot_duration());

  // Inputs within their bounds can still overflow together (fading of 1e300):
  // a metric that is not a number is refused, not printed as null. A CRB may
  // be +inf (no sensing power on the target), printed as null.
  const auto finite = [&](const std::vector<double>& values, const char* key) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]) && !(key == std::string("crb") && values[i] == INFINITY))
        r.fail(key + Reader::idx(i), "is not finite: the inputs overflow double precision");
  };
  finite(m.sinr, "sinr");
  finite(m.rate, "rate");
  finite(m.crb, "crb");
  finite(m.power, "power");
  json out;
  out["sinr"] = m.sinr;
  out["rate"] = m.rate;
  json crb = json::array();
  for (double c : m.crb) crb.push_back(std::isfinite(c) ? json(c) : json(nullptr));
  out["crb"] = crb;
  out["power"] = m.power;

  if (in.contains("trajectory")) {
    const json& tj = r.array_of(in.at("trajectory"), "trajectory", U, "one path per UAV");
    std::vector<double> energy;
    for (std::size_t u = 0; u < U; ++u) {
      const std::string key = "trajectory" + Reader::idx(u);
      r.array(tj[u], key);
      if (tj[u].size() < 2) r.fail(key, "needs at least 2 positions o[0..N]");
      model::Path path;
      for (std::size_t n = 0; n < tj[u].size(); ++n) {
        const std::string pk = key + Reader::idx(n);
        r.array_of(tj[u][n], pk, 3, "x, y, H");
        path.push_back({r.coordinate(tj[u][n][0], pk), r.coordinate(tj[u][n][1], pk),
                        r.coordinate(tj[u][n][2], pk)});
      }
      energy.push_back(model::path_flight_energy(path, p.slot_duration(), p.energy));
    }
    finite(energy, "energy_flight");
    out["energy_flight"] = energy;
  }
  return out;
}

}  // namespace isac::io
