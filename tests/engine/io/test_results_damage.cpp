// Files damaged by hand (h5py: a value set, a dataset shortened or deleted)
// are refused on open with one line naming the dataset, before summary,
// export or resume read past a buffer or write anything.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "engine/io/results_csv.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_merge.hpp"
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

namespace {

// What `isac merge` and `isac run --resume` make of the file: "" when both
// accept it, else the first one-line error. A refused file is unchanged.
std::string merge_and_resume(const std::string& path, const params::SweepPlan& plan) {
  const std::string before = bytes_of(path);
  std::string refusal;
  for (const bool resume : {false, true}) {
    try {
      if (resume) {
        ResultsFile file = ResultsFile::resume(path, plan);
        file.close();
      } else {
        check_shards({path}, MergeOptions{});
      }
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      REQUIRE(what.find('\n') == std::string::npos);
      REQUIRE(bytes_of(path) == before);
      if (refusal.empty()) refusal = what;
    }
  }
  return refusal;
}

// Writes `bytes` at `at` of the file.
void patch(const std::string& path, std::size_t at, const std::string& bytes) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(at));
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A finished file of make_plan(2), and a copy of it to damage.
struct DamagedCopy {
  TempDir dir;
  params::SweepPlan plan = make_plan(2);  // finished_file's
  std::string original = bytes_of(finished_file(dir, "good.h5"));
  std::string path = dir.file("damaged.h5");
  // `path` made the original with `bytes` written at `at`.
  void damage(std::size_t at, const std::string& bytes) const {
    { std::ofstream(path, std::ios::binary | std::ios::trunc) << original; }
    patch(path, at, bytes);
  }
};

}  // namespace

// Bytes of HDF5's own structures that HDF5 1.10 trusts: a global heap
// object (where every string lives) of size 0 made it loop forever, a huge
// one read gigabytes; a driver-information address in the superblock is
// read only when a resume writes the file back, too late to refuse. Each is
// now refused on open, by every reader, and the file is left as it was.
TEST_CASE("damaged global heap objects and superblock addresses are refused on open",
          "[results][damage][hdf5]") {
  const DamagedCopy copy;
  const std::string& original = copy.original;
  const std::size_t heap = original.find(std::string("GCOL\1\0\0\0", 8));
  REQUIRE(heap != std::string::npos);
  // The first object's size (after the collection's and the object's headers).
  const std::size_t first_size = heap + 16 + 8;
  // A string's stored length (4 bytes before its heap reference) made
  // HDF5 copy up to 4 GB: for an attribute it is checked against the heap
  // object, for a dataset the allocation is bounded by the file's size. An
  // object index past the collection's table made HDF5 read out of bounds.
  const auto reference = [&](const std::string& text) {
    const std::size_t data = original.find(text, heap);
    REQUIRE(data != std::string::npos);
    const std::uint32_t index = static_cast<unsigned char>(original[data - 16]) |
                                static_cast<unsigned char>(original[data - 15]) << 8;
    std::string pattern(16, '\0');
    const std::uint32_t length = static_cast<std::uint32_t>(text.size());
    const std::uint64_t address = heap;
    std::memcpy(&pattern[0], &length, 4);
    std::memcpy(&pattern[4], &address, 8);
    std::memcpy(&pattern[12], &index, 4);
    const std::size_t at = original.find(pattern);
    REQUIRE(at != std::string::npos);
    return at;
  };
  struct Damage {
    std::size_t at;
    std::string bytes;
    const char* expected;
  };
  const Damage damages[] = {
      {first_size, std::string(8, '\0'), "global heap collection at byte"},
      {first_size + 7, "\x7f", "global heap collection at byte"},
      {heap + 8 + 7, "\x01", "global heap collection at byte"},  // its own size
      {55, std::string(1, '\0'), "driver information address"},
      {24, "\x08", "base address"},
      {reference("isac-results") + 3, "\x7f", "attribute format claims"},
      {reference("isac-results") + 13, "\x7f", "attribute format names object"},  // its index
      {reference("seed = 7\n") + 3, "\x7f", "/job_file_text holds a reference"},
      {reference("seed = 7\n") + 13, "\x7f", "/job_file_text holds a reference"},
  };
  for (const Damage& d : damages) {
    copy.damage(d.at, d.bytes);
    INFO("byte " << d.at);
    CHECK_THAT(read_everything(copy.path), Catch::Contains(d.expected));
    CHECK_THAT(merge_and_resume(copy.path, copy.plan), Catch::Contains(d.expected));
  }
}
