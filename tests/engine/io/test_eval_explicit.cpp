// `isac eval` takes any consistent explicit input (docs/model.md §8): its
// sizes come from the arrays, and params need only say what differs.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/io/eval_json.hpp"

using namespace isac;
using nlohmann::json;

namespace {

// U UAVs at 150 m over a line, one user and one target each, M antennas,
// every fading entry 1 and identity-like beams.
json explicit_input(int uavs, int antennas, const json& params) {
  const json one = json::array({1.0, 0.0}), zero = json::array({0.0, 0.0});
  json in;
  in["params"] = params;
  for (int u = 0; u < uavs; ++u) {
    in["uavs"].push_back({100.0 * u, 250.0, 150.0});
    in["users"].push_back({100.0 * u + 20, 200.0});
    in["user_uav"].push_back(u);
    in["targets"].push_back({100.0 * u - 20, 300.0});
    in["target_uav"].push_back(u);
  }
  json vector = json::array(), matrix = json::array();
  for (int a = 0; a < antennas; ++a) {
    vector.push_back(a == 0 ? one : zero);
    json row = json::array();
    for (int b = 0; b < antennas; ++b) row.push_back(a == b ? json::array({0.01, 0.0}) : zero);
    matrix.push_back(row);
  }
  for (int u = 0; u < uavs; ++u) {
    json per_user = json::array();
    for (int v = 0; v < uavs; ++v) per_user.push_back(vector);
    in["nlos_user"].push_back(per_user);
    in["nlos_echo"].push_back(matrix);
    in["g"].push_back(vector);
    in["isens"].push_back(matrix);
  }
  return in;
}

std::string error_of(const json& in) {
  try {
    io::evaluate_json(in, "in.json");
  } catch (const io::EvalInputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("eval takes 1, 2 and 4 UAVs with only uavs and antennas in params", "[eval]") {
  for (const int uavs : {1, 2, 4}) {
    INFO(uavs << " UAVs");
    const json out =
        io::evaluate_json(explicit_input(uavs, 2, {{"uavs", uavs}, {"antennas", 2}}), "in.json");
    REQUIRE(out["rate"].size() == static_cast<std::size_t>(uavs));
    REQUIRE(out["crb"].size() == static_cast<std::size_t>(uavs));
    for (const auto& r : out["rate"]) CHECK(std::isfinite(r.get<double>()));
  }
}

TEST_CASE("eval does not apply rules of flights and clusters it does not use", "[eval]") {
  // A horizon no straight line can fly, and clusters for another count.
  CHECK(error_of(explicit_input(2, 2, {{"horizon", 10}})) == "(no error)");
  CHECK(error_of(explicit_input(2, 2, {{"uavs", 2}, {"separation_min", 100}})) == "(no error)");
}

TEST_CASE("eval refuses per-UAV counts that differ from its arrays", "[eval][bad_input]") {
  CHECK(error_of(explicit_input(2, 2, {{"users_per_uav", 3}})) ==
        "in.json: params.users_per_uav: does not match the arrays, which give [1, 1]");
  CHECK(error_of(explicit_input(2, 2, {{"targets_per_uav", {1, 2}}})) ==
        "in.json: params.targets_per_uav: does not match the arrays, which give [1, 1]");
  CHECK(error_of(explicit_input(2, 2, {{"users_per_uav", 1}, {"targets_per_uav", 1}})) ==
        "(no error)");
  // Every bad value is listed, on one line.
  CHECK(error_of(explicit_input(2, 2, {{"slots", 0}, {"kappa", -1}})) ==
        "in.json: kappa: must be >= 0, got -1; slots: must be in [2, 1000000], got 0");
}
