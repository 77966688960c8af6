// `isac summary` and `isac export` on several results files of different job
// files: one table whose key columns are the keys that differ between them,
// with each file's numbers as its own summary and export give them.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/engine/cli/cli_support.hpp"

using namespace isac::cli::test;

namespace {

// Two studies an advisor would stack: 2 UAVs over two thresholds, 3 UAVs at
// the default one, with other seeds.
const char* kTwoUavs =
    "realizations = 3\nseed = 1\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n"
    "algorithms = [\"fixed\", \"bfwot\"]\nuavs = 2\ncrb_threshold = [1e-6, 5e-6]\n";
const char* kThreeUavs =
    "realizations = 2\nseed = 2\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n"
    "algorithms = [\"fixed\"]\nuavs = 3\n";

struct Stack {
  TempDir dir;
  std::string a = dir.file("two.h5"), b = dir.file("three.h5");
  Stack() {
    REQUIRE(run_isac("run " + dir.file("two.toml", kTwoUavs) + " -o " + a + " --quiet").code == 0);
    REQUIRE(run_isac("run " + dir.file("three.toml", kThreeUavs) + " -o " + b + " --quiet").code ==
            0);
  }
};

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, by);) out.push_back(part);
  return out;
}

// The CSV's header cells, without quoted commas (the header has none).
std::vector<std::string> header_of(const std::string& csv) {
  return split(csv.substr(0, csv.find('\n')), ',');
}

}  // namespace

TEST_CASE("summary of several files: the differing keys as columns, each file's own numbers") {
  const Stack s;
  const Output json = run_isac("summary " + s.a + " " + s.b + " --json");
  INFO(json.err);
  REQUIRE(json.code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  REQUIRE(j.at("files").size() == 2);
  CHECK(j["files"][0].at("file") == s.a);
  CHECK(j["files"][1].at("done") == 2);
  CHECK(j["files"][1].at("provenance").at("shard").at("end") == 2);
  const std::vector<std::string> keys = j.at("keys");
  for (const char* k : {"uavs", "users_per_uav", "crb_threshold", "cluster_centres", "seed"})
    CHECK(std::find(keys.begin(), keys.end(), k) != keys.end());
  for (const char* k : {"antennas", "slots", "p_max_dbm"})
    CHECK(std::find(keys.begin(), keys.end(), k) == keys.end());

  // Each file's rows are its own summary's, with the stacked keys as values.
  REQUIRE(j.at("rows").size() == 4 + 1);
  for (int f = 0; f < 2; ++f) {
    const Output own = run_isac("summary " + (f == 0 ? s.a : s.b) + " --json");
    REQUIRE(own.code == 0);
    const nlohmann::json alone = nlohmann::json::parse(own.out);
    std::size_t matched = 0;
    for (const nlohmann::json& row : j["rows"]) {
      if (row.at("file") != f) continue;
      const nlohmann::json& mine = alone.at("rows").at(matched++);
      CHECK(row.at("sum_rate") == mine.at("sum_rate"));
      CHECK(row.at("algorithm") == mine.at("algorithm"));
      CHECK(row.at("n") == mine.at("n"));
      CHECK(row.at("values").at("uavs") == (f == 0 ? 2 : 3));
      CHECK(row.at("values").at("seed") == f + 1);
    }
    CHECK(matched == alone.at("rows").size());
  }

  const Output table = run_isac("summary " + s.a + " " + s.b);
  REQUIRE(table.code == 0);
  CHECK_THAT(table.out, Catch::StartsWith("2 results files; means with 95% Student-t"));
  CHECK_THAT(table.out, Catch::Contains("[2] " + s.b + ": 2 of 2 jobs done"));
  CHECK_THAT(table.out, Catch::Contains("file  uavs  users_per_uav"));

  const Output all = run_isac("summary " + s.a + " " + s.b + " --all-keys --json");
  REQUIRE(all.code == 0);
  const std::vector<std::string> every = nlohmann::json::parse(all.out).at("keys");
  CHECK(every.size() > keys.size());
  CHECK(std::find(every.begin(), every.end(), "antennas") != every.end());
}

TEST_CASE("export of several files: a file column, the stacked keys, every done job") {
  const Stack s;
  const Output stacked = run_isac("export " + s.a + " " + s.b + " --csv");
  REQUIRE(stacked.code == 0);
  const std::vector<std::string> header = header_of(stacked.out);
  REQUIRE(header.size() > 5);
  CHECK(header[0] == "file");
  CHECK(header[1] == "job");
  CHECK(std::find(header.begin(), header.end(), "uavs") != header.end());
  CHECK(std::find(header.begin(), header.end(), "antennas") == header.end());
  const std::vector<std::string> rows = split(stacked.out, '\n');
  CHECK(rows.size() == 1 + 12 + 2);

  // The scalars of a file's rows are those its own export writes.
  const Output own = run_isac("export " + s.b + " --csv");
  REQUIRE(own.code == 0);
  const std::vector<std::string> own_rows = split(own.out, '\n');
  const std::string sum_rate_tail = [&] {
    const std::string& row = own_rows.at(1);
    return row.substr(row.find(",fixed,0,") + 9);  // swept keys (none) and scalars
  }();
  CHECK_THAT(rows.at(13), Catch::EndsWith(sum_rate_tail));
  CHECK_THAT(rows.at(13), Catch::StartsWith(s.b + ",0,fixed,0,3,"));
}

TEST_CASE("a bad file among several is named; the output may not be one of the inputs") {
  const Stack s;
  const Output missing = run_isac("summary " + s.a + " " + s.dir.file("none.h5"));
  CHECK(missing.code == 2);
  CHECK(lines(missing.err) == 1);
  CHECK_THAT(missing.err, Catch::Contains("none.h5"));
  const Output over = run_isac("export " + s.a + " " + s.b + " --csv -o " + s.b);
  CHECK(over.code == 2);
  CHECK_THAT(over.err, Catch::Contains("is the input file"));
}
