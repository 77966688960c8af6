// Job files: loading, expansion order and counts, and one exact message for
// every class of problem (docs/job-files.md lists them).
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/params/param_key.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/shard_split.hpp"

using namespace isac;

namespace {

const std::vector<std::string> kKnown{"fixed", "bfwot", "twobf", "proposed", "a2c"};

std::string fixture(const std::string& name) {
  return std::string(ISAC_SOURCE_DIR) + "/tests/engine/sweep/jobs/" + name;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

params::SweepPlan plan_of(const std::string& text) {
  return sweep::parse_job_file(text, "job.toml", kKnown);
}

std::vector<std::string> problems_of(const std::string& text) {
  try {
    sweep::parse_job_file(text, "job.toml", kKnown);
  } catch (const sweep::JobFileError& e) {
    return e.problems();
  }
  return {};
}

using Lines = std::vector<std::string>;

}  // namespace

TEST_CASE("FNV-1a 64 matches its published test vectors", "[job_file]") {
  CHECK(sweep::fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(sweep::fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(sweep::fnv1a64("foobar") == 0x85944171f73967e8ull);
}

TEST_CASE("a quick sweep over the CRB threshold", "[job_file]") {
  const std::string path = fixture("quick.toml");
  const params::SweepPlan plan = sweep::load_job_file(path, kKnown);
  const std::string text = read_text(path);
  CHECK(plan.job_file_path == path);
  CHECK(plan.job_file_text == text);
  CHECK(plan.job_file_hash == sweep::fnv1a64(text));
  CHECK(plan.seed == 7);
  CHECK(plan.realizations == 20);
  CHECK(plan.algorithms == Lines{"fixed"});
  CHECK(plan.swept_keys == Lines{"crb_threshold"});
  REQUIRE(plan.points.size() == 5);
  CHECK(plan.job_count() == 100);
  const std::vector<double> gamma{5e-7, 1e-6, 2e-6, 5e-6, 1e-5};
  const Lines text_of{"5e-07", "1e-06", "2e-06", "5e-06", "1e-05"};
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(plan.points[i].params.crb_threshold == gamma[i]);
    CHECK(plan.points[i].swept_values == Lines{text_of[i]});
    const auto json = nlohmann::json::parse(plan.points[i].json);
    CHECK(json.size() == params::scenario_keys().size());
    CHECK(json["crb_threshold"] == gamma[i]);
    CHECK(json["p_max_dbm"] == 30.0);
    CHECK(json["noise_dbm"] == -110.0);
  }
}

TEST_CASE("the cartesian product turns the last swept key fastest", "[job_file]") {
  const params::SweepPlan plan = sweep::load_job_file(fixture("sweep_order.toml"), kKnown);
  CHECK(plan.swept_keys == Lines{"slots", "p_max_dbm", "users_per_uav"});
  REQUIRE(plan.points.size() == 12);
  const std::vector<int> slots{20, 50};
  const std::vector<double> dbm{20, 25.5, 30};
  const std::vector<std::vector<int>> users{{3, 4, 5}, {4, 4, 4}};
  for (std::size_t i = 0; i < 12; ++i) {
    INFO("point " << i);
    const model::ScenarioParams& p = plan.points[i].params;
    CHECK(p.slots == slots[i / 6]);
    CHECK(p.p_max == Approx(std::pow(10.0, (dbm[i / 2 % 3] - 30) / 10)).epsilon(1e-14));
    CHECK(p.users_per_uav == users[i % 2]);
    CHECK(p.targets_per_uav == std::vector<int>{2, 2, 2});
    const auto json = nlohmann::json::parse(plan.points[i].json);
    CHECK(json["p_max_dbm"] == dbm[i / 2 % 3]);
    CHECK(json["slots"] == slots[i / 6]);
  }
  CHECK(plan.points[3].swept_values == Lines{"20", "25.5", "[4, 4, 4]"});
  CHECK(plan.points[10].swept_values == Lines{"50", "30.0", "[3, 4, 5]"});
}

TEST_CASE("every key reaches its field of ScenarioParams", "[job_file]") {
  const params::SweepPlan plan = sweep::load_job_file(fixture("full.toml"), kKnown);
  CHECK(plan.swept_keys.empty());
  REQUIRE(plan.points.size() == 1);
  CHECK(plan.points[0].swept_values.empty());
  CHECK(plan.seed == 11);
  CHECK(plan.realizations == 2);
  const model::ScenarioParams& p = plan.points[0].params;
  CHECK(p.uavs == 2);
  CHECK(p.antennas == 4);
  CHECK(p.users_per_uav == std::vector<int>{2, 3});
  CHECK(p.targets_per_uav == std::vector<int>{1, 2});
  CHECK(p.area_size == 600.0);
  CHECK((p.start.x == 10.0 && p.start.y == 300.0 && p.start.z == 160.0));
  CHECK((p.end.x == 590.0 && p.end.y == 300.0 && p.end.z == 165.0));
  CHECK(p.horizon == 60.0);
  CHECK(p.slots == 40);
  CHECK(p.speed_min == 9.5);
  CHECK(p.speed_max == 21.0);
  CHECK(p.heading_max == 1.2);
  CHECK(p.altitude_min == 140.0);
  CHECK(p.altitude_max == 210.0);
  CHECK(p.speed_max_3d == 22.0);
  CHECK(p.separation_min == 6.0);
  CHECK(p.alpha0 == Approx(1e-6).epsilon(1e-14));
  CHECK(p.noise_power == Approx(1e-13).epsilon(1e-14));
  CHECK(p.p_max == Approx(0.5011872336272722).epsilon(1e-14));
  CHECK(p.los_c == 10.0);
  CHECK(p.los_d == 0.2);
  CHECK(p.kappa == 0.5);
  CHECK(p.rcs == Approx(0.1).epsilon(1e-14));
  CHECK(p.crb_threshold == 2e-6);
  CHECK(p.energy_budget == 50000.0);
  CHECK(p.energy.c0 == 80.0);
  CHECK(p.energy.c1 == 90.0);
  CHECK(p.energy.c2 == 12.0);
  CHECK(p.energy.rotor_tip_speed == 110.0);
  CHECK(p.energy.fuselage_drag_ratio == 0.5);
  CHECK(p.energy.rotor_solidity == 0.04);
  CHECK(p.energy.air_density == 1.2);
  CHECK(p.energy.rotor_disc_area == 0.6);
  CHECK(p.energy.hover_velocity == 4.1);
  CHECK(p.replay_size == 2000);
  CHECK(p.batch_size == 64);
  REQUIRE(p.cluster_centres.size() == 2);
  CHECK((p.cluster_centres[1].x == 450.0 && p.cluster_centres[1].y == 450.0));
  CHECK(p.user_radius == 40.0);
  CHECK(p.target_radius == 90.0);
}

TEST_CASE("an empty job file is one point of defaults", "[job_file]") {
  const params::SweepPlan plan = plan_of("# nothing\n");
  REQUIRE(plan.points.size() == 1);
  CHECK(plan.algorithms == Lines{"fixed"});
  CHECK(plan.realizations == 1);
  CHECK(plan.seed == 0);
  CHECK(plan.job_count() == 1);
  CHECK(plan.points[0].params.users_per_uav == model::ScenarioParams{}.users_per_uav);
}

TEST_CASE("per-UAV keys: one integer, one list, or a list of lists", "[job_file][per_uav]") {
  CHECK(plan_of("users_per_uav = 4").points[0].params.users_per_uav == std::vector<int>{4, 4, 4});
  CHECK(plan_of("users_per_uav = [5, 4, 3]").points.size() == 1);
  const auto swept = plan_of("targets_per_uav = [[1, 2, 3], 2]");
  REQUIRE(swept.points.size() == 2);
  CHECK(swept.points[0].params.targets_per_uav == std::vector<int>{1, 2, 3});
  CHECK(swept.points[1].params.targets_per_uav == std::vector<int>{2, 2, 2});
  CHECK(swept.points[1].swept_values == Lines{"[2, 2, 2]"});
  const auto two = plan_of(
      "uavs = 2\nusers_per_uav = 3\ntargets_per_uav = 1\n"
      "cluster_centres = [[100, 100], [400, 400]]");
  CHECK(two.points[0].params.users_per_uav == std::vector<int>{3, 3});
  const auto starts = plan_of("start = [[0, 250, 150], [0, 200, 160]]");
  REQUIRE(starts.points.size() == 2);
  CHECK(starts.points[1].params.start.y == 200.0);
  CHECK(starts.swept_keys == Lines{"start"});
  const auto centres = plan_of(
      "cluster_centres = [[[125, 125], [250, 400], [375, 125]], "
      "[[100, 100], [200, 200], [300, 300]]]");
  REQUIRE(centres.points.size() == 2);
  CHECK(centres.points[1].params.cluster_centres[2].x == 300.0);
  CHECK(centres.points[1].swept_values ==
        Lines{"[[100.0, 100.0], [200.0, 200.0], [300.0, 300.0]]"});
}

TEST_CASE("algorithms: names, a single name, did you mean", "[job_file][errors]") {
  CHECK(plan_of("algorithms = \"bfwot\"").algorithms == Lines{"bfwot"});
  const auto plan = plan_of("algorithms = [\"proposed\", \"a2c\"]\nrealizations = 3");
  CHECK(plan.job_count() == 6);
  CHECK(problems_of("algorithms = [\"fixed\", \"propsed\"]") ==
        Lines{"job.toml:1: algorithms: entry 2: unknown algorithm \"propsed\"; did you mean "
              "\"proposed\"? (known: fixed, bfwot, twobf, proposed, a2c)"});
  CHECK(problems_of("algorithms = [\"fixed\", \"fixed\"]") ==
        Lines{"job.toml:1: algorithms: entry 2: \"fixed\" is listed twice"});
  CHECK(problems_of("algorithms = []") ==
        Lines{"job.toml:1: algorithms: expected a list of algorithm names, got an empty list"});
  CHECK(problems_of("algorithms = [3]") ==
        Lines{"job.toml:1: algorithms: expected an algorithm name, got an integer (3)"});
  CHECK_THROWS_AS(sweep::parse_job_file("", "job.toml", {"proposed"}), sweep::JobFileError);
}

TEST_CASE("unknown keys get the closest key", "[job_file][errors]") {
  CHECK(problems_of("uavz = 3") == Lines{"job.toml:1: uavz: unknown key; did you mean \"uavs\"?"});
  CHECK(problems_of("\n\nrealisations = 3") ==
        Lines{"job.toml:3: realisations: unknown key; did you mean \"realizations\"?"});
  CHECK(problems_of("[energy]\nc0 = 3") == Lines{"job.toml:1: energy: tables are not supported: "
                                                 "every key stands at the top level or in [zip] "
                                                 "(did you mean \"energy_c0\"?)"});
  CHECK(problems_of("scenario = { uavs = 3 }") ==
        Lines{"job.toml:1: scenario: tables are not supported: every key stands at the top level "
              "or in [zip] "
              "(did you mean \"start\"?)"});
  // The names of the paper and the figures, and any case.
  CHECK(problems_of("p_max = 1") ==
        Lines{"job.toml:1: p_max: unknown key; did you mean \"p_max_dbm\"?"});
  CHECK(problems_of("Gamma = 1e-6") ==
        Lines{"job.toml:1: Gamma: unknown key; did you mean \"crb_threshold\"?"});
  CHECK(problems_of("ANTENNAS = 4") ==
        Lines{"job.toml:1: ANTENNAS: unknown key; did you mean \"antennas\"?"});
}

TEST_CASE("wrong types", "[job_file][errors]") {
  CHECK(problems_of("speed_max = \"fast\"") ==
        Lines{"job.toml:1: speed_max: expected a number, got a string (\"fast\")"});
  CHECK(problems_of("antennas = 2.5") ==
        Lines{"job.toml:1: antennas: expected an integer, got a float (2.5)"});
  CHECK(problems_of("slots = 50.0") ==
        Lines{"job.toml:1: slots: expected an integer, got a float (50.0)"});
  CHECK(problems_of("kappa = true") ==
        Lines{"job.toml:1: kappa: expected a number, got a boolean (true)"});
  CHECK(problems_of("horizon = 1979-05-27") ==
        Lines{"job.toml:1: horizon: expected a number, got a date"});
  CHECK(problems_of("start = [0, 250]") ==
        Lines{"job.toml:1: start: expected [x, y, z], got a list of 2 entries"});
  CHECK(problems_of("end = [500, \"x\", 150]") ==
        Lines{"job.toml:1: end: y: expected a number, got a string (\"x\")"});
  CHECK(problems_of("cluster_centres = [[1, 2], [3]]") ==
        Lines{"job.toml:1: cluster_centres: centre 2: expected [x, y], got a list of 1 entry"});
  CHECK(problems_of("users_per_uav = \"3\"") ==
        Lines{"job.toml:1: users_per_uav: expected a list of integers (one per UAV) or one "
              "integer, got a string (\"3\")"});
  CHECK(problems_of("energy_preset = 2019") ==
        Lines{"job.toml:1: energy_preset: expected one of \"paper\", \"zeng2019\", got an "
              "integer (2019)"});
  CHECK(problems_of("seed = 1.5") ==
        Lines{"job.toml:1: seed: expected an integer, got a float (1.5)"});
}

TEST_CASE("out-of-range values", "[job_file][errors]") {
  CHECK(problems_of("slots = 1") == Lines{"job.toml:1: slots: must be in [2, 1000000], got 1"});
  CHECK(problems_of("uavs = 0") == Lines{"job.toml:1: uavs: must be in [1, 1000], got 0"});
  CHECK(problems_of("heading_max = 0") ==
        Lines{"job.toml:1: heading_max: must be in (0, 1.5707963267948966], got 0"});
  CHECK(problems_of("heading_max = 1.6") ==
        Lines{"job.toml:1: heading_max: must be in (0, 1.5707963267948966], got 1.6"});
  CHECK(problems_of("area_size = -5") == Lines{"job.toml:1: area_size: must be > 0, got -5"});
  CHECK(problems_of("crb_threshold = 0.0") ==
        Lines{"job.toml:1: crb_threshold: must be > 0, got 0.0"});
  CHECK(problems_of("speed_min = -1.0") == Lines{"job.toml:1: speed_min: must be >= 0, got -1.0"});
  CHECK(problems_of("noise_dbm = 400") ==
        Lines{"job.toml:1: noise_dbm: must be in [-300, 300], got 400"});
  CHECK(problems_of("los_c = nan") == Lines{"job.toml:1: los_c: must be finite, got nan"});
  CHECK(problems_of("start = [0, 250, inf]") ==
        Lines{"job.toml:1: start: z: must be finite, got inf"});
  CHECK(problems_of("users_per_uav = [3, 0, 5]") ==
        Lines{"job.toml:1: users_per_uav: entry 2: must be in [1, 10000], got 0"});
  CHECK(problems_of("realizations = 0") ==
        Lines{"job.toml:1: realizations: must be in [1, 10000000], got 0"});
  CHECK(problems_of("seed = -1") == Lines{"job.toml:1: seed: must be >= 0, got -1"});
}

TEST_CASE("sweep entries are reported at their own line", "[job_file][errors]") {
  CHECK(problems_of("crb_threshold = [\n  1e-6,\n  \"x\",\n  -2e-6,\n]") ==
        Lines{"job.toml:3: crb_threshold: sweep entry 2: expected a number, got a string (\"x\")",
              "job.toml:4: crb_threshold: sweep entry 3: must be > 0, got -2e-06"});
  CHECK(problems_of("crb_threshold = []") ==
        Lines{"job.toml:1: crb_threshold: an empty list sweeps over no values"});
  CHECK(problems_of("realizations = [1, 2]") ==
        Lines{"job.toml:1: realizations: cannot be swept: it is the number of realizations at "
              "every point; give one integer"});
  CHECK(problems_of("seed = [1, 2]") ==
        Lines{"job.toml:1: seed: cannot be swept: give one integer (every job derives its random "
              "stream from it)"});
}

TEST_CASE("syntax errors carry toml++'s line", "[job_file][errors]") {
  const Lines lines = problems_of("uavs = 3\nantennas = = 4\n");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("job.toml:2: syntax: ", 0) == 0);
  CHECK(problems_of("uavs = 3\nuavs = 4").at(0).rfind("job.toml:2: syntax: ", 0) == 0);
  const Lines from_file = [] {
    try {
      sweep::load_job_file(fixture("bad_syntax.toml"), kKnown);
    } catch (const sweep::JobFileError& e) {
      return e.problems();
    }
    return Lines{};
  }();
  REQUIRE(from_file.size() == 1);
  CHECK(from_file[0].rfind(fixture("bad_syntax.toml") + ":2: syntax: ", 0) == 0);
}

TEST_CASE("a missing file is one problem", "[job_file][errors]") {
  try {
    sweep::load_job_file(fixture("no_such_file.toml"), kKnown);
    FAIL("no error");
  } catch (const sweep::JobFileError& e) {
    CHECK(std::string(e.what()) ==
          fixture("no_such_file.toml") + ": cannot read the job file: no such file");
  }
}

TEST_CASE("contradictions between keys", "[job_file][errors][contradictions]") {
  CHECK(problems_of("altitude_min = 210") ==
        Lines{"job.toml:1: altitude_min: altitude_min = 210.0 exceeds altitude_max = 200.0"});
  // The file gives only altitude_max, so the problem is reported there.
  CHECK(problems_of("altitude_max = 140") ==
        Lines{"job.toml:1: altitude_max: altitude_min = 150.0 exceeds altitude_max = 140.0"});
  CHECK(problems_of("speed_min = 30") ==
        Lines{"job.toml:1: speed_min: speed_min = 30.0 exceeds speed_max = 20.0"});
  CHECK(problems_of("users_per_uav = [3, 4]") ==
        Lines{"job.toml:1: users_per_uav: users_per_uav has 2 entries but uavs = 3 (one per UAV)"});
  // Per-UAV keys given explicitly must fit uavs; those not given follow it.
  CHECK(problems_of("uavs = 2\nusers_per_uav = [3, 4, 5]") ==
        Lines{"job.toml:2: users_per_uav: users_per_uav has 3 entries but uavs = 2 (one per UAV)"});
  CHECK(problems_of("speed_max = 9\nspeed_min = 5") ==
        Lines{"job.toml:1: speed_max: end is 500.0 m from start horizontally, farther than "
              "speed_max * horizon = 9.0 * 50.0 = 450.0 m"});
  CHECK(problems_of("cluster_centres = [[125, 125], [250, 600], [375, 125]]") ==
        Lines{"job.toml:1: cluster_centres: centre 2 [250.0, 600.0] is outside the area [0, "
              "area_size]^2 with area_size = 500.0"});
  CHECK(problems_of("area_size = 300") ==
        Lines{"job.toml:1: area_size: centre 2 [250.0, 400.0] is outside the area [0, "
              "area_size]^2 with area_size = 300.0"});
  CHECK(problems_of("batch_size = 4096") ==
        Lines{"job.toml:1: batch_size: batch_size = 4096 exceeds replay_size = 1600"});
}

TEST_CASE("start and end must lie within the altitude limits",
          "[job_file][errors][contradictions]") {
  CHECK(problems_of("end = [500, 250, 205]\nspeed_max_3d = 100") ==
        Lines{"job.toml:1: end: end altitude 205.0 is outside [altitude_min, altitude_max] = "
              "[150.0, 200.0]"});
  CHECK(problems_of("altitude_min = 160\nspeed_max_3d = 100") ==
        Lines{"job.toml:1: altitude_min: start altitude 150.0 is outside [altitude_min, "
              "altitude_max] = [160.0, 200.0]",
              "job.toml:1: altitude_min: end altitude 150.0 is outside [altitude_min, "
              "altitude_max] = [160.0, 200.0]"});
}

TEST_CASE("end must be reachable within the horizon", "[job_file][errors][contradictions]") {
  CHECK(problems_of("speed_max_3d = 9") ==
        Lines{"job.toml:1: speed_max_3d: end is 500.0 m from start, farther than speed_max_3d * "
              "horizon = 9.0 * 50.0 = 450.0 m",
              "job.toml:1: speed_max_3d: the straight-line baseline changes altitude by up to "
              "10.0 m in its first or last slot, a 3D step of 14.142135623730951 m, more than "
              "speed_max_3d * horizon / slots = 9.0 m"});
  // Exactly tight: 500 m at 20 m/s takes 25 s (all UAVs at 150 m: no climb).
  CHECK(problems_of("horizon = 25\nslots = 25\nseparation_min = 0").empty());
  // With the default separation the baseline's first slot climbs 10 m besides the 20 m.
  CHECK(problems_of("horizon = 25\nslots = 25").size() == 1);
  CHECK(problems_of("end = [0, 250, 150]") ==
        Lines{"job.toml:1: end: end is horizontally at start, so headings (measured from the "
              "direction start -> end) have no reference"});
}

TEST_CASE("speed_min must not force an overshoot of end", "[job_file][errors][contradictions]") {
  // 10 m/s for 50 s at the widest heading 5 pi/12 still advances 500 cos(75 deg) = 129.4 m.
  CHECK(problems_of("end = [100, 250, 150]") ==
        Lines{"job.toml:1: end: at speed_min = 10.0 m/s for horizon = 50.0 s with headings within "
              "heading_max = 1.3089969389957472 rad, every UAV advances at least "
              "129.40952255126038 m towards end, more than the 100.0 m from start to end"});
  CHECK(problems_of("end = [130, 250, 150]").empty());
  CHECK(problems_of("end = [100, 250, 150]\nheading_max = 1.5").empty());
}

TEST_CASE("the straight-line baseline must fit the altitude range and the 3D speed",
          "[job_file][errors][contradictions]") {
  CHECK(
      problems_of("separation_min = 30") ==
      Lines{"job.toml:1: separation_min: the straight-line baseline flies UAV u at altitude_min "
            "+ u * separation_min, up to 150.0 + 2 * 30.0 = 210.0 m, above altitude_max = 200.0"});
  // Climbing 2 * 8 = 16 m while advancing 10 m is a 18.9 m step: within 20 m.
  CHECK(problems_of("separation_min = 8").empty());
  CHECK(problems_of("separation_min = 9") ==
        Lines{"job.toml:1: separation_min: the straight-line baseline changes altitude by up to "
              "18.0 m in its first or last slot, a 3D step of 20.591260281974 m, more than "
              "speed_max_3d * horizon / slots = 20.0 m"});
}

TEST_CASE("a contradiction at several points is one line with its count",
          "[job_file][errors][contradictions]") {
  CHECK(problems_of("altitude_max = [190, 140, 130]") ==
        Lines{"job.toml:1: altitude_max: altitude_min = 150.0 exceeds altitude_max = 140.0 (at 2 "
              "of 3 points, first where altitude_max = 140.0)"});
  CHECK(problems_of("crb_threshold = [1e-6, 2e-6]\nspeed_min = 25") ==
        Lines{"job.toml:2: speed_min: speed_min = 25.0 exceeds speed_max = 20.0 (at all 2 "
              "points)"});
  // A sweep over uavs needs per-UAV lists of every length: the product holds mismatches.
  const Lines lines = problems_of(
      "uavs = [2, 3]\nusers_per_uav = 3\ntargets_per_uav = 2\n"
      "cluster_centres = [[[100, 100], [200, 200]], [[100, 100], [200, 200], [300, 300]]]");
  // Both mismatches are one kind of problem at the same key: one line.
  CHECK(lines == Lines{"job.toml:4: cluster_centres: cluster_centres has 3 entries but uavs = 2 "
                       "(one per UAV) (at 2 of 4 points, first where uavs = 2, cluster_centres = "
                       "[[100.0, 100.0], [200.0, 200.0], [300.0, 300.0]])"});
}

TEST_CASE("a key with a bad value raises no contradiction of its own", "[job_file][errors]") {
  CHECK(problems_of("altitude_min = \"high\"\naltitude_max = 100") ==
        Lines{"job.toml:1: altitude_min: expected a number, got a string (\"high\")"});
}

TEST_CASE("every problem of a file, in line order", "[job_file][errors]") {
  const std::string path = fixture("bad_keys.toml");
  Lines lines;
  try {
    sweep::load_job_file(path, kKnown);
  } catch (const sweep::JobFileError& e) {
    lines = e.problems();
    CHECK(std::string(e.what()).find(lines.back()) != std::string::npos);
  }
  const Lines expected{
      ":2: uavz: unknown key; did you mean \"uavs\"?",
      ":3: speed_max: expected a number, got a string (\"fast\")",
      ":4: slots: must be in [2, 1000000], got 1",
      ":5: antennas: expected an integer, got a float (2.5)",
      ":6: heading_max: must be in (0, 1.5707963267948966], got 2.0",
      ":7: crb_threshold: sweep entry 2: must be > 0, got -1e-06",
      ":8: users_per_uav: entry 2: must be in [1, 10000], got 0",
      ":9: start: expected [x, y, z], got a list of 2 entries",
      ":10: realizations: cannot be swept: it is the number of realizations at every point; give "
      "one integer",
      ":11: algorithms: unknown algorithm \"fixd\"; did you mean \"fixed\"? (known: fixed, bfwot, "
      "twobf, proposed, a2c)",
      ":12: energy_preset: unknown value \"zeng\"; did you mean \"zeng2019\"? (one of \"paper\", "
      "\"zeng2019\")",
  };
  REQUIRE(lines.size() == expected.size());
  for (std::size_t i = 0; i < lines.size(); ++i) CHECK(lines[i] == path + expected[i]);
}

TEST_CASE("contradictions of a fixture, each at the key at fault", "[job_file][errors]") {
  const std::string path = fixture("bad_contradictions.toml");
  Lines lines;
  try {
    sweep::load_job_file(path, kKnown);
  } catch (const sweep::JobFileError& e) {
    lines = e.problems();
  }
  const Lines expected{
      ":2: altitude_min: start altitude 150.0 is outside [altitude_min, altitude_max] = [160.0, "
      "200.0] (at 1 of 3 points, first where altitude_min = 160.0)",
      ":2: altitude_min: end altitude 150.0 is outside [altitude_min, altitude_max] = [160.0, "
      "200.0] (at 1 of 3 points, first where altitude_min = 160.0)",
      ":2: altitude_min: the straight-line baseline changes altitude by up to 20.0 m in its first "
      "or last slot, a 3D step of 22.360679774997898 m, more than speed_max_3d * horizon / slots "
      "= 20.0 m (at 1 of 3 points, first where altitude_min = 160.0)",
      ":2: altitude_min: altitude_min = 210.0 exceeds altitude_max = 200.0 (at 2 of 3 points, "
      "first where altitude_min = 210.0)",
      ":3: speed_min: speed_min = 25.0 exceeds speed_max = 20.0 (at all 3 points)",
      ":4: targets_per_uav: targets_per_uav has 2 entries but uavs = 3 (one per UAV) (at all 3 "
      "points)",
      ":5: cluster_centres: centre 2 [250.0, 600.0] is outside the area [0, area_size]^2 with "
      "area_size = 500.0 (at all 3 points)",
      ":6: batch_size: batch_size = 4096 exceeds replay_size = 1600 (at all 3 points)",
  };
  REQUIRE(lines.size() == expected.size());
  for (std::size_t i = 0; i < lines.size(); ++i) CHECK(lines[i] == path + expected[i]);
}

TEST_CASE("sweeps beyond the limits are refused before expansion", "[job_file][errors]") {
  CHECK(problems_of("crb_threshold = [1e-6, 2e-6, 5e-6, 1e-5]\nrealizations = 3000000") ==
        Lines{"job.toml:2: realizations: the sweep expands to 4 points x 3000000 realizations x 1 "
              "algorithm = 12000000 jobs, more than the 10000000 allowed"});
  // Exactly at the limit is accepted.
  CHECK(problems_of("crb_threshold = [1e-6, 2e-6]\nrealizations = 2500000\n"
                    "algorithms = [\"fixed\", \"bfwot\"]")
            .empty());
  std::string ten = "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]";
  std::string big = "uavs = " + ten + "\nantennas = " + ten +
                    "\nslots = [2, 3, 4, 5, 6, 7, 8, 9, "
                    "10, 11]\nreplay_size = " +
                    ten +
                    "\nbatch_size = [1, 2, 3, 4, 5, 6, 7, 8, 9, "
                    "10, 11, 12]\n";
  CHECK(problems_of(big) == Lines{"job.toml:5: batch_size: the sweep expands to 120000 points, "
                                  "more than the 100000 allowed"});
  // 10^20 points saturates rather than wrapping round to a small count.
  std::string huge;
  for (const char* key : {"los_c",           "los_d",
                          "kappa",           "crb_threshold",
                          "energy_budget",   "energy_c0",
                          "energy_c1",       "energy_c2",
                          "rotor_tip_speed", "fuselage_drag_ratio",
                          "rotor_solidity",  "air_density",
                          "rotor_disc_area", "hover_velocity",
                          "user_radius",     "target_radius",
                          "area_size",       "horizon",
                          "speed_max_3d",    "separation_min"})
    huge += std::string(key) + " = " + ten + "\n";
  CHECK(problems_of(huge) == Lines{"job.toml:1: los_c: the sweep expands to more than 10^19 "
                                   "points, more than the 100000 allowed"});
  std::string many = "crb_threshold = [";
  for (int i = 1; i <= 100; ++i) many += (i > 1 ? ", " : "") + std::to_string(i) + "e-7";
  many += "]\nrealizations = 1000000";
  CHECK(problems_of(many) ==
        Lines{"job.toml:2: realizations: the sweep expands to 100 points x 1000000 realizations x "
              "1 algorithm = 100000000 jobs, more than the 10000000 allowed"});
}

TEST_CASE("energy presets can be swept; explicit constants win", "[job_file]") {
  const auto plan = plan_of("energy_preset = [\"paper\", \"zeng2019\"]\nhover_velocity = 4.2");
  REQUIRE(plan.points.size() == 2);
  CHECK(plan.points[0].params.energy.c0 == 798.6);
  CHECK(plan.points[1].params.energy.c0 == 79.86);
  CHECK(plan.points[1].params.energy.rotor_solidity == 0.05);
  CHECK(plan.points[0].params.energy.hover_velocity == 4.2);
  CHECK(plan.points[1].params.energy.hover_velocity == 4.2);
  const auto json = nlohmann::json::parse(plan.points[1].json);
  CHECK(json["energy_preset"] == "zeng2019");
  CHECK(json["energy_c1"] == 88.63);
  CHECK(plan.points[1].swept_values == Lines{"\"zeng2019\""});
}

TEST_CASE("uavs alone is a scenario: per-UAV keys not given follow the UAV count",
          "[job_file][per_uav]") {
  const params::SweepPlan two = plan_of("uavs = 2");
  REQUIRE(two.points.size() == 1);
  const model::ScenarioParams& p = two.points[0].params;
  CHECK(p.users_per_uav == std::vector<int>{3, 4});
  CHECK(p.targets_per_uav == std::vector<int>{2, 3});
  REQUIRE(p.cluster_centres.size() == 2);
  CHECK(p.cluster_centres[0].x == Approx(500.0 / 3));
  CHECK(p.cluster_centres[1].y == 400.0);

  // One sweep over the UAV count, every point consistent.
  const params::SweepPlan sweep = plan_of("uavs = [1, 2, 3, 4]");
  REQUIRE(sweep.points.size() == 4);
  for (const params::ParameterPoint& pt : sweep.points) {
    const auto n = static_cast<std::size_t>(pt.params.uavs);
    CHECK(pt.params.users_per_uav.size() == n);
    CHECK(pt.params.targets_per_uav.size() == n);
    CHECK(pt.params.cluster_centres.size() == n);
  }
  // At 3 UAVs the layout is the paper's defaults, bit for bit.
  const model::ScenarioParams defaults;
  const model::ScenarioParams& three = sweep.points[2].params;
  CHECK(three.users_per_uav == std::vector<int>{3, 4, 5});
  CHECK(three.targets_per_uav == std::vector<int>{2, 3, 4});
  CHECK(plan_of("uavs = 3").points[0].json == plan_of("").points[0].json);
  for (std::size_t u = 0; u < 3; ++u) {
    CHECK(three.cluster_centres[u].x == defaults.cluster_centres[u].x);
    CHECK(three.cluster_centres[u].y == defaults.cluster_centres[u].y);
  }
  CHECK(defaults.cluster_centres[0].x == 125.0);
  CHECK(defaults.cluster_centres[1].x == 250.0);
  CHECK(defaults.cluster_centres[1].y == 400.0);
  CHECK(defaults.cluster_centres[2].x == 375.0);
  CHECK(defaults.cluster_centres[2].y == 125.0);
  // The straight-line baseline stacks the UAVs by separation_min and climbs
  // in one slot: 5 UAVs need a longer first slot or a smaller spacing.
  CHECK(problems_of("uavs = 5").size() == 1);
  CHECK(problems_of("uavs = 5\nseparation_min = 3").empty());
  // An explicit per-UAV count still expands to the point's UAVs.
  CHECK(plan_of("uavs = [2, 4]\nusers_per_uav = 1").points[1].params.users_per_uav ==
        std::vector<int>{1, 1, 1, 1});
}

TEST_CASE("a bad uavs raises no per-UAV length problems", "[job_file][errors]") {
  CHECK(problems_of("uavs = 2.0\nusers_per_uav = [3, 4]") ==
        Lines{"job.toml:1: uavs: expected an integer, got a float (2.0)"});
}

TEST_CASE("[zip]: keys swept in step, one axis of the product", "[job_file][zip]") {
  const params::SweepPlan plan = plan_of(
      "crb_threshold = [1e-6, 5e-6]\n"
      "[zip]\nuavs = [2, 3, 4]\np_max_dbm = [20, 25, 30]\n");
  // 2 x 3 points, not 2 x 3 x 3; the group turns fastest (it comes last).
  REQUIRE(plan.points.size() == 6);
  CHECK(plan.swept_keys == Lines{"crb_threshold", "uavs", "p_max_dbm"});
  const int uavs[] = {2, 3, 4, 2, 3, 4};
  const double dbm[] = {20, 25, 30, 20, 25, 30};
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("point " << i);
    const model::ScenarioParams& p = plan.points[i].params;
    CHECK(p.crb_threshold == (i < 3 ? 1e-6 : 5e-6));
    CHECK(p.uavs == uavs[i]);
    CHECK(p.p_max == Approx(std::pow(10.0, dbm[i] / 10.0) / 1000.0));
    CHECK(p.users_per_uav.size() == static_cast<std::size_t>(uavs[i]));
  }
  CHECK(plan.points[4].swept_values == Lines{"5e-06", "3", "25.0"});

  // Named groups are one axis each, in file order.
  const params::SweepPlan two = plan_of(
      "[zip.a]\nuavs = [2, 3]\np_max_dbm = [20, 30]\n"
      "[zip.b]\nslots = [20, 30, 50]\nhorizon = [40, 45, 50]\n");
  REQUIRE(two.points.size() == 6);
  CHECK(two.points[1].params.uavs == 2);
  CHECK(two.points[1].params.slots == 30);
  CHECK(two.points[1].params.horizon == 45);
  CHECK(two.points[3].params.uavs == 3);
  CHECK(two.points[3].params.slots == 20);
}

TEST_CASE("[zip]: what a group refuses", "[job_file][zip][errors]") {
  CHECK(problems_of("[zip]\nuavs = [2, 3]\np_max_dbm = [20, 25, 30]") ==
        Lines{"job.toml:3: p_max_dbm: [zip] sweeps its keys in step, but this one has 3 values "
              "and uavs 2"});
  CHECK(problems_of("[zip]\nuavs = 2") ==
        Lines{"job.toml:2: uavs: a key of [zip] takes a list of values, one per point of the "
              "group"});
  CHECK(problems_of("[zip]\nrealizations = [2]") ==
        Lines{"job.toml:2: realizations: only scenario keys can be zipped"});
  CHECK(problems_of("uavs = 3\n[zip]\nuavs = [2, 3]") ==
        Lines{"job.toml:3: uavs: is given twice (at line 1)"});
  CHECK(problems_of("[zip]\nuavz = [2]") ==
        Lines{"job.toml:2: uavz: unknown key; did you mean \"uavs\"?"});
  CHECK(problems_of("[zip]\nuavs = [2, 3]\n[zip.b]\nslots = [20]") ==
        Lines{"job.toml:1: zip: holds either keys (one group) or [zip.NAME] tables (one group "
              "each), not both"});
  CHECK(problems_of("[zip]") == Lines{"job.toml:1: zip: an empty group zips no keys"});
  CHECK(problems_of("zip = 3") ==
        Lines{"job.toml:1: zip: expected a table of keys swept in step ([zip], "
              "docs/job-files.md), got an integer (3)"});
  // A contradiction at some zipped points names the group's values there.
  CHECK(problems_of("[zip]\nuavs = [2, 5]\nslots = [50, 50]") ==
        Lines{"job.toml:3: slots: the straight-line baseline changes altitude by up to 20.0 m "
              "in its first or last slot, a 3D step of 22.360679774997898 m, more than "
              "speed_max_3d * horizon / slots = 20.0 m (at 1 of 2 points, first where uavs = 5, "
              "slots = 50)"});
}

// `realizations = { min, max, ci_rel, batch }`: the precision-driven form of
// the key, its defaults, and one line per problem naming the field.
TEST_CASE("a precision target plans its most realizations per point", "[job_file][precision]") {
  const params::SweepPlan plan = plan_of(
      "realizations = { min = 20, max = 200, ci_rel = 0.01 }\ncrb_threshold = [1e-6, 5e-6]\n"
      "algorithms = [\"fixed\", \"bfwot\"]\n");
  CHECK(plan.precision.active());
  CHECK(plan.precision.min == 20);
  CHECK(plan.precision.max == 200);
  CHECK(plan.precision.batch == 20);  // by default one batch is min realizations
  CHECK(plan.precision.ci_rel == 0.01);
  CHECK(plan.realizations == 200);
  CHECK(plan.job_count() == 2 * 200 * 2);

  const params::SweepPlan fixed = plan_of("realizations = 7\n");
  CHECK_FALSE(fixed.precision.active());
  CHECK(fixed.realizations == 7);

  CHECK(plan_of("realizations = { min = 2, max = 2, ci_rel = 0.5, batch = 3 }\n").precision.batch ==
        3);
}

TEST_CASE("a bad precision target is refused field by field", "[job_file][precision]") {
  CHECK(problems_of("realizations = { min = 20, max = 200 }\n") ==
        Lines{"job.toml:1: realizations.ci_rel: is missing"});
  CHECK(problems_of("realizations = { min = 1, max = 200, ci_rel = 0.1 }\n") ==
        Lines{"job.toml:1: realizations.min: must be in [2, 10000000], got 1"});
  CHECK(problems_of("realizations = { min = 20, max = 10, ci_rel = 0.1 }\n") ==
        Lines{"job.toml:1: realizations.max: must be at least min (20), got 10"});
  CHECK(problems_of("realizations = { min = 20, max = 30, ci_rel = 1.5 }\n") ==
        Lines{"job.toml:1: realizations.ci_rel: must be in (0, 1), a fraction of the mean, got "
              "1.5"});
  CHECK(problems_of("realizations = { min = 20, max = 30, ci_rel = \"1%\" }\n") ==
        Lines{"job.toml:1: realizations.ci_rel: expected a number, got a string (\"1%\")"});
  const Lines unknown = problems_of("realizations = { min = 2, max = 3, ci_rel = 0.1, n = 4 }\n");
  REQUIRE(unknown.size() == 1);
  CHECK_THAT(unknown[0], Catch::StartsWith("job.toml:1: realizations.n: unknown field"));
}

TEST_CASE("a precision-driven sweep is not split into shards", "[job_file][precision]") {
  const params::SweepPlan plan = plan_of("realizations = { min = 4, max = 40, ci_rel = 0.05 }\n");
  CHECK(sweep::split_shards(plan, 1).bounds.back() == plan.job_count());
  CHECK_THROWS_WITH(sweep::split_shards(plan, 2),
                    Catch::Contains("a precision-driven sweep cannot be sharded"));
}
