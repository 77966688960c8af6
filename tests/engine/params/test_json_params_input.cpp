// Hostile `params` objects of `isac eval` (ones that invite a cut message, a
// whole value echoed, an unchecked scenario): each pins the one-line message
// the reader gives for it.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/params/json_params.hpp"
#include "engine/params/param_value.hpp"

using namespace isac;

namespace {

std::string error_of(const nlohmann::json& params) {
  try {
    params::params_from_json(params, "in.json");
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a key with a NUL is shown whole, escaped", "[json_params][bad_input]") {
  nlohmann::json params;
  params[std::string("slots\0", 6)] = 3;
  // what() is a C string: the raw NUL used to end the message at "slots".
  const std::string message = error_of(params);
  CHECK(message == R"(in.json: "slots\u0000": unknown key; did you mean "slots"?)");
  CHECK(std::string(message.c_str()) == message);
}

TEST_CASE("a huge string value is cut in the message", "[json_params][bad_input]") {
  const std::string huge(20'000'000, 'x');
  for (const char* key : {"bf_comm_step", "energy_preset", "speed_max", "start"}) {
    INFO(key);
    const std::string message = error_of({{key, huge}});
    CHECK(message.size() < 300);
    CHECK(message.find(std::string(params::kShownChars, 'x') + "\"...") != std::string::npos);
  }
  const std::string huge_key(20'000'000, 'k');
  const std::string message = error_of({{huge_key, 1}});
  CHECK(message.size() < 300);
}

TEST_CASE("many unknown keys make one line that counts them", "[json_params][bad_input]") {
  nlohmann::json params = nlohmann::json::object();
  for (int i = 0; i < 200'000; ++i) params["unknown_" + std::to_string(i)] = i;
  const std::string message = error_of(params);
  CHECK(message.find('\n') == std::string::npos);
  CHECK(message.find("(and 199980 more problems)") != std::string::npos);
}

TEST_CASE("eval params pass the checks across keys of a job file", "[json_params]") {
  // 500 m from start to end cannot be flown in 10 s at 20 m/s.
  // Every problem, on one line.
  CHECK(error_of({{"horizon", 10}}) ==
        "in.json: horizon: end is 500.0 m from start horizontally, farther than speed_max * "
        "horizon = 20.0 * 10.0 = 200.0 m; horizon: end is 500.0 m from start, farther than "
        "speed_max_3d * horizon = 20.0 * 10.0 = 200.0 m; horizon: the straight-line baseline "
        "changes altitude by up to 10.0 m in its first or last slot, a 3D step of "
        "14.142135623730951 m, more than speed_max_3d * horizon / slots = 4.0 m");
  CHECK(error_of({{"altitude_min", 210}}) ==
        "in.json: altitude_min: altitude_min = 210.0 exceeds altitude_max = 200.0");
  // The per-UAV keys not given follow uavs; those given must fit it.
  CHECK(error_of({{"uavs", 2}}) == "(no error)");
  CHECK(error_of({{"uavs", 2}, {"users_per_uav", {3, 4, 5}}}) ==
        "in.json: users_per_uav: users_per_uav has 3 entries but uavs = 2 (one per UAV)");
  CHECK(error_of({{"batch_size", 4096}, {"replay_size", 100}}) ==
        "in.json: batch_size: batch_size = 4096 exceeds replay_size = 100");
  // Given together, the keys agree.
  CHECK(error_of({{"uavs", 2},
                  {"users_per_uav", 3},
                  {"targets_per_uav", 1},
                  {"cluster_centres", {{100, 100}, {400, 400}}}}) == "(no error)");
  CHECK(error_of({{"horizon", 10}, {"speed_max", 51}, {"speed_max_3d", 100}}) == "(no error)");
}
