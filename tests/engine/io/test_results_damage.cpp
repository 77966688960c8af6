// Files damaged by hand (h5py: a value set, a dataset shortened or deleted)
// are refused on open with one line naming the dataset, before summary,
// export or resume read past a buffer or write anything.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "engine/io/results_csv.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/io/results_summary.hpp"
#include "tests/engine/io/results_damage.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

// A finished file of make_plan(2): 18 jobs of three shapes.
std::string finished_file(const TempDir& dir, const std::string& name) {
  const params::SweepPlan plan = make_plan(2);
  const std::string path = dir.file(name);
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  std::vector<std::size_t> all(plan.job_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  file.write(make_records(plan, all));
  file.close();
  return path;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What a reader does with the file: "" when summary and export both work,
// else the one-line error.
std::string read_everything(const std::string& path) {
  try {
    const ResultsReader reader(path);
    summarize(reader);
    std::ostringstream csv;
    write_results_csv(reader, csv);
    for (std::size_t i = 0; i < reader.job_count(); ++i) reader.job(i);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    REQUIRE(what.find('\n') == std::string::npos);
    REQUIRE_THAT(what, Catch::StartsWith(path));
    return what;
  }
  return "";
}

}  // namespace

TEST_CASE("an offset set far out of range is refused, not followed", "[io]") {
  TempDir dir;
  const double value = GENERATE(1e15, -1e15);
  const std::string path = finished_file(dir, "offset.h5");
  set_value(path, "/results/energy_per_uav_offset", 1, value);
  REQUIRE_THAT(read_everything(path),
               Catch::Contains("is damaged") && Catch::Contains("/results/energy_per_uav_offset"));
}

TEST_CASE("a per-job dataset shorter than the job count is refused", "[io]") {
  TempDir dir;
  const std::string name = GENERATE(as<std::string>{}, "/results/sum_rate", "/results/done",
                                    "/results/status", "/results/history", "/results/users",
                                    "/timing/wall_time_s", "/results/trajectory_shape");
  const std::string path = finished_file(dir, "short.h5");
  resize_rows(path, name, 3);
  INFO(name);
  REQUIRE_THAT(read_everything(path), Catch::Contains("is damaged") && Catch::Contains(name));
}

TEST_CASE("a deleted dataset is named", "[io]") {
  TempDir dir;
  const std::string name = GENERATE(as<std::string>{}, "/results/sum_rate", "/results/done",
                                    "/results/history_offset", "/jobs/point", "/algorithms");
  const std::string path = finished_file(dir, "deleted.h5");
  delete_dataset(path, name);
  INFO(name);
  REQUIRE_THAT(read_everything(path), Catch::Contains(name));
}

TEST_CASE("flags and statuses outside their values are refused", "[io]") {
  TempDir dir;
  const std::string path = finished_file(dir, "flags.h5");
  SECTION("done = 2") {
    set_value(path, "/results/done", 4, 2);
    REQUIRE_THAT(read_everything(path), Catch::Contains("/results/done holds 2 at job 4"));
  }
  SECTION("an unknown status") {
    set_value(path, "/results/status", 0, 17);
    REQUIRE_THAT(read_everything(path), Catch::Contains("unknown status 17"));
  }
  SECTION("a history longer than its capacity") {
    set_value(path, "/results/history_length", 2, 1e6);
    REQUIRE_THAT(read_everything(path), Catch::Contains("/results/history_length"));
  }
  SECTION("a shape row that does not match the offsets") {
    set_value(path, "/results/trajectory_shape", 1, 1000);
    REQUIRE_THAT(read_everything(path), Catch::Contains("/results/trajectory_shape"));
  }
}

TEST_CASE("resume refuses a damaged file and leaves it as it was", "[io]") {
  TempDir dir;
  const std::string name =
      GENERATE(as<std::string>{}, "/results/history", "/results/users", "/timing/wall_time_s");
  const std::string path = finished_file(dir, "resume.h5");
  resize_rows(path, name, 5);
  const std::string before = bytes_of(path);
  INFO(name);
  REQUIRE_THROWS_AS(ResultsFile::resume(path, make_plan(2)), ResultsFileError);
  REQUIRE_THROWS_WITH(ResultsFile::resume(path, make_plan(2)), Catch::Contains(name));
  REQUIRE(bytes_of(path) == before);
}

TEST_CASE("every single edit of every dataset is read or refused in one line", "[io]") {
  // Each edit on its own copy of a valid file: delete, shorten by one,
  // lengthen by one, and set element 0 to a huge, a negative and a NaN value.
  TempDir dir;
  const std::string original = finished_file(dir, "original.h5");
  const std::vector<std::function<void(const std::string&, const std::string&)>> edits = {
      [](const std::string& f, const std::string& d) { delete_dataset(f, d); },
      [](const std::string& f, const std::string& d) { resize_rows(f, d, 17); },
      [](const std::string& f, const std::string& d) { resize_rows(f, d, 40); },
      [](const std::string& f, const std::string& d) { set_value(f, d, 0, 1e300); },
      [](const std::string& f, const std::string& d) { set_value(f, d, 0, -7); },
      [](const std::string& f, const std::string& d) { set_value(f, d, 1, std::nan("")); },
  };
  std::size_t refused = 0, cases = 0;
  for (const std::string& name : results_dataset_names(original)) {
    for (std::size_t e = 0; e < edits.size(); ++e) {
      const std::string copy = dir.file("edit.h5");
      std::filesystem::copy_file(original, copy, std::filesystem::copy_options::overwrite_existing);
      edits[e](copy, name);
      INFO(name << ", edit " << e);
      refused += !read_everything(copy).empty();
      ++cases;
    }
  }
  CHECK(cases > 200);
  CHECK(refused > cases / 3);
}
