// The key registry: names and defaults against docs/model.md §1, unit
// conversions against their closed forms, value text against toml++'s own
// reading of it, and the JSON path of `isac eval`.
#include <toml++/toml.h>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/params/closest_name.hpp"
#include "engine/params/json_params.hpp"
#include "engine/params/param_key.hpp"
#include "engine/params/scenario_point.hpp"

using namespace isac;
using params::ParamValue;

namespace {

model::ScenarioParams defaults_from_registry() {
  const std::vector<const ParamValue*> none(params::scenario_keys().size(), nullptr);
  return params::to_params(params::complete_point(none));
}

model::ScenarioParams from_json_text(const std::string& text) {
  return params::params_from_json(nlohmann::json::parse(text), "in.json");
}

std::string json_error(const std::string& text) {
  try {
    params::params_from_json(nlohmann::json::parse(text), "in.json");
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return "(no error)";
}

void check_same(const model::ScenarioParams& a, const model::ScenarioParams& b) {
  CHECK(a.uavs == b.uavs);
  CHECK(a.antennas == b.antennas);
  CHECK(a.users_per_uav == b.users_per_uav);
  CHECK(a.targets_per_uav == b.targets_per_uav);
  CHECK(a.area_size == b.area_size);
  CHECK(a.start.x == b.start.x);
  CHECK(a.start.y == b.start.y);
  CHECK(a.start.z == b.start.z);
  CHECK(a.end.x == b.end.x);
  CHECK(a.end.y == b.end.y);
  CHECK(a.end.z == b.end.z);
  CHECK(a.horizon == b.horizon);
  CHECK(a.slots == b.slots);
  CHECK(a.speed_min == b.speed_min);
  CHECK(a.speed_max == b.speed_max);
  CHECK(a.heading_max == b.heading_max);
  CHECK(a.altitude_min == b.altitude_min);
  CHECK(a.altitude_max == b.altitude_max);
  CHECK(a.speed_max_3d == b.speed_max_3d);
  CHECK(a.separation_min == b.separation_min);
  CHECK(a.alpha0 == b.alpha0);
  CHECK(a.noise_power == b.noise_power);
  CHECK(a.p_max == b.p_max);
  CHECK(a.rcs == b.rcs);
  CHECK(a.los_c == b.los_c);
  CHECK(a.los_d == b.los_d);
  CHECK(a.kappa == b.kappa);
  CHECK(a.crb_threshold == b.crb_threshold);
  CHECK(a.energy_budget == b.energy_budget);
  CHECK(a.energy.c0 == b.energy.c0);
  CHECK(a.energy.c1 == b.energy.c1);
  CHECK(a.energy.c2 == b.energy.c2);
  CHECK(a.energy.rotor_tip_speed == b.energy.rotor_tip_speed);
  CHECK(a.energy.fuselage_drag_ratio == b.energy.fuselage_drag_ratio);
  CHECK(a.energy.rotor_solidity == b.energy.rotor_solidity);
  CHECK(a.energy.air_density == b.energy.air_density);
  CHECK(a.energy.rotor_disc_area == b.energy.rotor_disc_area);
  CHECK(a.energy.hover_velocity == b.energy.hover_velocity);
  CHECK(a.replay_size == b.replay_size);
  CHECK(a.batch_size == b.batch_size);
  CHECK(a.algorithm.bf_max_iterations == b.algorithm.bf_max_iterations);
  CHECK(a.algorithm.bf_tolerance == b.algorithm.bf_tolerance);
  CHECK(a.algorithm.bf_comm_step == b.algorithm.bf_comm_step);
  CHECK(a.algorithm.bf_relaxation == b.algorithm.bf_relaxation);
  CHECK(a.algorithm.bcd_max_iterations == b.algorithm.bcd_max_iterations);
  CHECK(a.algorithm.bcd_tolerance == b.algorithm.bcd_tolerance);
  CHECK(a.algorithm.bcd_patience == b.algorithm.bcd_patience);
  CHECK(a.algorithm.bcd_start_patience == b.algorithm.bcd_start_patience);
  CHECK(a.algorithm.rl_episodes == b.algorithm.rl_episodes);
  CHECK(a.algorithm.rl_hidden == b.algorithm.rl_hidden);
  CHECK(a.algorithm.rl_agents == b.algorithm.rl_agents);
  REQUIRE(a.cluster_centres.size() == b.cluster_centres.size());
  for (std::size_t u = 0; u < a.cluster_centres.size(); ++u) {
    CHECK(a.cluster_centres[u].x == b.cluster_centres[u].x);
    CHECK(a.cluster_centres[u].y == b.cluster_centres[u].y);
  }
  CHECK(a.user_radius == b.user_radius);
  CHECK(a.target_radius == b.target_radius);
}

}  // namespace

TEST_CASE(
    "the registry holds exactly the keys of docs/model.md section 1, energy_preset and the "
    "algorithm settings",
    "[param_keys]") {
  const std::vector<std::string> model_table{"uavs",
                                             "antennas",
                                             "users_per_uav",
                                             "targets_per_uav",
                                             "area_size",
                                             "start",
                                             "end",
                                             "horizon",
                                             "slots",
                                             "speed_min",
                                             "speed_max",
                                             "heading_max",
                                             "heading_change_max",
                                             "altitude_min",
                                             "altitude_max",
                                             "speed_max_3d",
                                             "separation_min",
                                             "alpha0_db",
                                             "noise_dbm",
                                             "p_max_dbm",
                                             "los_c",
                                             "los_d",
                                             "kappa",
                                             "rcs_dbsm",
                                             "crb_threshold",
                                             "energy_budget",
                                             "energy_c0",
                                             "energy_c1",
                                             "energy_c2",
                                             "rotor_tip_speed",
                                             "fuselage_drag_ratio",
                                             "rotor_solidity",
                                             "air_density",
                                             "rotor_disc_area",
                                             "hover_velocity",
                                             "replay_size",
                                             "batch_size",
                                             "cluster_centres",
                                             "user_radius",
                                             "target_radius"};
  std::vector<std::string> registry;
  for (const auto& k : params::scenario_keys()) registry.push_back(k.name);
  std::vector<std::string> expected = model_table;
  expected.push_back("energy_preset");
  for (const char* k : {"bf_max_iterations", "bf_tolerance", "bf_comm_step", "bf_relaxation",
                        "bcd_max_iterations", "bcd_tolerance", "bcd_patience", "bcd_start_patience",
                        "rl_episodes", "rl_hidden", "rl_agents"})
    expected.push_back(k);
  std::sort(registry.begin(), registry.end());
  std::sort(expected.begin(), expected.end());
  CHECK(registry == expected);
  for (const auto& k : params::scenario_keys()) {
    INFO(k.name);
    CHECK(!k.meaning.empty());
    CHECK(std::holds_alternative<std::monostate>(k.field) == (k.name == "energy_preset"));
  }
}

// The defaults are ScenarioParams{}'s, read in job-file units: converting
// them back (dB to linear) must give exactly the same parameters.
TEST_CASE("registry defaults read back to exactly ScenarioParams{}", "[param_keys]") {
  check_same(defaults_from_registry(), model::ScenarioParams{});
}

TEST_CASE("registry defaults in job-file units are docs/model.md section 1's", "[param_keys]") {
  const auto value = [](const char* name) {
    return params::scenario_keys()[*params::find_scenario_key(name)].default_value;
  };
  CHECK(value("alpha0_db").real == -70.0);
  CHECK(value("noise_dbm").real == -110.0);
  CHECK(value("p_max_dbm").real == 30.0);
  CHECK(value("rcs_dbsm").real == -17.0);
  CHECK(value("heading_max").real == Approx(5 * 3.141592653589793 / 12).epsilon(1e-15));
  CHECK(params::to_toml_text(value("users_per_uav")) == "[3, 4, 5]");
  CHECK(params::to_toml_text(value("cluster_centres")) ==
        "[[125.0, 125.0], [250.0, 400.0], [375.0, 125.0]]");
}

TEST_CASE("dB and dBm convert to linear units", "[param_keys]") {
  CHECK(params::dbm_to_watts(30.0) == Approx(1.0).epsilon(1e-15));
  CHECK(params::dbm_to_watts(0.0) == Approx(1e-3).epsilon(1e-15));
  CHECK(params::dbm_to_watts(-110.0) == Approx(1e-14).epsilon(1e-14));
  CHECK(params::db_to_linear(-70.0) == Approx(1e-7).epsilon(1e-14));
  CHECK(params::db_to_linear(3.0) == Approx(1.9952623149688795).epsilon(1e-15));
  const auto p =
      from_json_text(R"({"p_max_dbm": 20, "noise_dbm": -90.5, "alpha0_db": -60, "rcs_dbsm": 10})");
  CHECK(p.p_max == Approx(0.1).epsilon(1e-14));
  CHECK(p.noise_power == Approx(std::pow(10.0, -12.05)).epsilon(1e-14));
  CHECK(p.alpha0 == Approx(1e-6).epsilon(1e-14));
  CHECK(p.rcs == Approx(10.0).epsilon(1e-14));
}

TEST_CASE("edit distance and the closest name", "[param_keys]") {
  CHECK(params::edit_distance("kitten", "sitting") == 3);
  CHECK(params::edit_distance("flaw", "lawn") == 2);
  CHECK(params::edit_distance("", "abc") == 3);
  CHECK(params::edit_distance("uavs", "uavs") == 0);
  CHECK(params::closest_name("pmax_dbm", {"p_max_dbm", "noise_dbm", "alpha0_db"}) == "p_max_dbm");
  CHECK(params::closest_name("anntenas", {"uavs", "antennas"}) == "antennas");
  // Case is ignored, and the notation of the paper and the docs is known.
  const std::vector<std::string> algorithms{"fixed", "bfwot", "twobf", "proposed", "a2c", "sca"};
  CHECK(params::closest_name("BFWOT", algorithms) == "bfwot");
  CHECK(params::closest_name("SCA", algorithms) == "sca");
  CHECK(params::closest_name("TWOBF", algorithms) == "twobf");
  CHECK(params::closest_name("DDPG", algorithms) == "proposed");
  CHECK(params::closest_name("d_min", {"speed_min", "separation_min"}) == "separation_min");
  // An alias whose name is not a candidate falls back to the distance.
  CHECK(params::closest_name("p_max", {"speed_max", "uavs"}) == "speed_max");
}

TEST_CASE("TOML text of values reads back through toml++ as the same value", "[param_keys]") {
  const std::vector<ParamValue> values{
      ParamValue::of_real(1e-6),
      ParamValue::of_real(500.0),
      ParamValue::of_real(-0.136),
      ParamValue::of_real(0.1 + 0.2),
      ParamValue::of_integer(-42),
      ParamValue::of_string("tab\there \"quoted\" back\\slash"),
      ParamValue::of_array({ParamValue::of_integer(3), ParamValue::of_integer(4)}),
  };
  CHECK(params::to_toml_text(values[0]) == "1e-06");
  CHECK(params::to_toml_text(values[1]) == "500.0");
  CHECK(params::to_toml_text(values[6]) == "[3, 4]");
  for (const ParamValue& v : values) {
    const std::string text = params::to_toml_text(v);
    INFO(text);
    const toml::table t = toml::parse("x = " + text);
    const toml::node& n = *t.get("x");
    switch (v.kind) {
      case ParamValue::Kind::real:
        REQUIRE(n.is_floating_point());
        CHECK(n.as_floating_point()->get() == v.real);
        break;
      case ParamValue::Kind::integer:
        REQUIRE(n.is_integer());
        CHECK(n.as_integer()->get() == v.integer);
        break;
      case ParamValue::Kind::string:
        REQUIRE(n.is_string());
        CHECK(n.as_string()->get() == v.text);
        break;
      default:
        REQUIRE(n.is_array());
        CHECK(n.as_array()->size() == v.items.size());
    }
  }
}

TEST_CASE("number ranges", "[param_keys]") {
  const params::NumberRange heading{0, 1.5, true, false};
  CHECK(!heading.contains(0.0));
  CHECK(heading.contains(1.5));
  CHECK(!heading.contains(1.5000001));
  CHECK(!heading.contains(std::nan("")));
  CHECK(heading.describe() == "in (0, 1.5]");
  CHECK(params::NumberRange{}.describe() == "finite");
  CHECK(!params::NumberRange{}.contains(INFINITY));
}

TEST_CASE("JSON params set the given keys, the others keep their defaults", "[param_keys][json]") {
  const model::ScenarioParams p = from_json_text(
      R"({"uavs": 2, "users_per_uav": 6, "targets_per_uav": 1, "cluster_centres": [[1, 2], [3, 4]],
          "start": [0, 0, 160], "crb_threshold": 5e-7})");
  CHECK(p.slots == model::ScenarioParams{}.slots);
  CHECK(p.uavs == 2);
  CHECK(p.users_per_uav == std::vector<int>{6, 6});  // one integer: the same for every UAV
  REQUIRE(p.cluster_centres.size() == 2);
  CHECK(p.cluster_centres[1].y == 4.0);
  CHECK(p.start.z == 160.0);
  CHECK(p.crb_threshold == 5e-7);
}

TEST_CASE("JSON params report one line naming the key", "[param_keys][json]") {
  CHECK(json_error(R"({"p_max_dmb": 20})") ==
        "in.json: p_max_dmb: unknown key; did you mean \"p_max_dbm\"?");
  CHECK(json_error(R"({"slots": 1})") == "in.json: slots: must be in [2, 1000000], got 1");
  CHECK(json_error(R"({"antennas": 2.0})") ==
        "in.json: antennas: expected an integer, got a float (2.0)");
  CHECK(json_error(R"({"speed_max": "fast"})") ==
        "in.json: speed_max: expected a number, got a string (\"fast\")");
  CHECK(json_error(R"({"crb_threshold": [1e-6, 2e-6]})") ==
        "in.json: crb_threshold: a list of values is a sweep, which only job files take");
  CHECK(json_error(R"({"seed": 3})") ==
        "in.json: seed: is a job-file setting, not a scenario parameter");
  CHECK(json_error(R"({"end": [1, 2, null]})") == "in.json: end: z: expected a number, got null");
  CHECK(json_error(R"({"slots": 0, "uavs": 0})") ==
        "in.json: slots: must be in [2, 1000000], got 0; uavs: must be in [1, 1000], got 0");
  CHECK(json_error(R"([1, 2])") == "in.json: params: expected an object, got a list of 2 entries");
  CHECK(json_error(R"({"uavs": 18446744073709551615})") ==
        "in.json: uavs: expected an integer, got an integer too large (18446744073709551615)");
}

TEST_CASE("energy presets supply the defaults of the energy constants", "[param_keys]") {
  const auto p = from_json_text(R"({"energy_preset": "zeng2019", "energy_c1": 90})");
  CHECK(p.energy.c0 == 79.86);
  CHECK(p.energy.c1 == 90.0);  // given explicitly: wins over the preset
  CHECK(p.energy.rotor_solidity == 0.05);
  CHECK(p.energy.hover_velocity == 4.03);
  CHECK(p.energy.air_density == model::EnergyConstants{}.air_density);
  CHECK(p.energy.c2 == model::EnergyConstants{}.c2);
  CHECK(json_error(R"({"energy_preset": "zeng"})") ==
        "in.json: energy_preset: unknown value \"zeng\"; did you mean \"zeng2019\"? (one of "
        "\"paper\", \"zeng2019\")");
}

TEST_CASE("a point's JSON reads back through the JSON path to the same parameters",
          "[param_keys][json]") {
  const auto& keys = params::scenario_keys();
  std::vector<std::optional<ParamValue>> given(keys.size());
  given[*params::find_scenario_key("uavs")] = ParamValue::of_integer(2);
  given[*params::find_scenario_key("targets_per_uav")] = ParamValue::of_integer(3);
  given[*params::find_scenario_key("users_per_uav")] =
      ParamValue::of_array({ParamValue::of_integer(2), ParamValue::of_integer(5)});
  given[*params::find_scenario_key("cluster_centres")] = ParamValue::of_array(
      {ParamValue::of_array({ParamValue::of_real(100), ParamValue::of_real(100)}),
       ParamValue::of_array({ParamValue::of_real(400), ParamValue::of_real(400)})});
  given[*params::find_scenario_key("p_max_dbm")] = ParamValue::of_real(23.5);
  given[*params::find_scenario_key("energy_preset")] = ParamValue::of_string("zeng2019");
  std::vector<const ParamValue*> pointers;
  for (const auto& g : given) pointers.push_back(g ? &*g : nullptr);
  const params::PointValues values = params::complete_point(pointers);
  const model::ScenarioParams direct = params::to_params(values);
  const std::string json = params::to_json_text(values);
  const nlohmann::json parsed = nlohmann::json::parse(json);
  CHECK(parsed.size() == keys.size());
  CHECK(parsed["p_max_dbm"] == 23.5);
  CHECK(parsed["targets_per_uav"] == nlohmann::json::parse("[3, 3]"));
  CHECK(parsed["energy_c0"] == 79.86);
  check_same(params::params_from_json(parsed, "point.json"), direct);
  CHECK(direct.p_max == Approx(std::pow(10.0, -0.65)).epsilon(1e-14));
}

TEST_CASE("docs/job-files.md holds the registry's key table", "[param_keys][docs]") {
  std::ifstream in(std::string(ISAC_SOURCE_DIR) + "/docs/job-files.md");
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().find(params::key_table_markdown()) != std::string::npos);
}
