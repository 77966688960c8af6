// Files the writer must not touch and files the reader cannot use are refused
// with one-line std::invalid_argument errors naming the file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/hdf5_error.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

bool one_line(const std::string& s) {
  return s.find('\n') == std::string::npos;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("create refuses an existing file unless forced", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    file.write(make_records(plan, {0, 1}));
  }
  const std::string error = error_of([&] { ResultsFile::create(path, plan, "test", false); });
  REQUIRE_THAT(
      error, Catch::StartsWith(path) && Catch::Contains("--force") && Catch::Contains("--resume"));
  REQUIRE(one_line(error));
  REQUIRE(ResultsReader(path).done()[0] == 1);  // untouched

  ResultsFile::create(path, plan, "test", true).close();
  REQUIRE(ResultsReader(path).done()[0] == 0);  // replaced by a fresh file
  REQUIRE_FALSE(std::filesystem::exists(ResultsFile::temporary_path(path)));
}

TEST_CASE("a leftover temporary file from a crashed creation is harmless", "[io]") {
  TempDir dir;
  const std::string path = dir.file("out.h5");
  std::ofstream(ResultsFile::temporary_path(path)) << "half-written garbage";
  ResultsFile::create(path, make_plan(), "test", false).close();
  REQUIRE_FALSE(std::filesystem::exists(ResultsFile::temporary_path(path)));
  REQUIRE(ResultsReader(path).job_count() == make_plan().job_count());
}

TEST_CASE("create refuses a path it cannot make", "[io]") {
  TempDir dir;
  const std::string missing = dir.file("no/such/dir/out.h5");
  REQUIRE_THROWS_WITH(ResultsFile::create(missing, make_plan(), "t", false),
                      Catch::StartsWith(missing) && Catch::Contains("does not exist"));
  REQUIRE_THROWS_AS(ResultsFile::create(dir.file(""), make_plan(), "t", true), ResultsFileError);
}

TEST_CASE("a swept key that cannot name a dataset is bad input", "[io]") {
  TempDir dir;
  params::SweepPlan plan = make_plan();
  plan.swept_keys[1] = "a/b";
  REQUIRE_THROWS_WITH(ResultsFile::create(dir.file("out.h5"), plan, "t", false),
                      Catch::Contains(plan.job_file_path) && Catch::Contains("a/b"));
  REQUIRE_FALSE(std::filesystem::exists(dir.file("out.h5")));
}

TEST_CASE("resume and the reader refuse files that are not ours", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();

  SECTION("an HDF5 file of someone else") {
    const std::string path = dir.file("foreign.h5");
    {
      const FileHandle f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), path,
                         "H5Fcreate");
      write_string_list(f.get(), "/data", {"x", "y"}, path);
    }
    for (const std::string& e : {error_of([&] { ResultsFile::resume(path, plan); }),
                                 error_of([&] { ResultsReader{path}; })}) {
      REQUIRE_THAT(e, Catch::StartsWith(path) && Catch::Contains("not an isac results file"));
      REQUIRE(one_line(e));
    }
  }
  SECTION("a text file") {
    const std::string path = dir.file("notes.h5");
    std::ofstream(path) << "not hdf5\n";
    REQUIRE_THROWS_WITH(ResultsFile::resume(path, plan),
                        Catch::StartsWith(path) && Catch::Contains("not an HDF5 file"));
    REQUIRE_THROWS_WITH(ResultsReader{path}, Catch::Contains("not an HDF5 file"));
  }
  SECTION("a missing file") {
    const std::string path = dir.file("missing.h5");
    REQUIRE_THROWS_WITH(ResultsFile::resume(path, plan), Catch::Contains("does not exist"));
    REQUIRE_THROWS_WITH(ResultsReader{path}, Catch::StartsWith(path));
  }
}

TEST_CASE("HDF5 failures become exceptions naming the file", "[io]") {
  TempDir dir;
  const std::string path = dir.file("out.h5");
  ResultsFile::create(path, make_plan(), "t", false).close();
  silence_hdf5_errors();
  const FileHandle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "H5Fopen");
  REQUIRE_THROWS_AS(open_dataset(f.get(), "/results/missing", path), Hdf5Error);
  REQUIRE_THROWS_WITH(open_dataset(f.get(), "/results/missing", path),
                      Catch::StartsWith(path) && Catch::Contains("/results/missing"));
  REQUIRE_THROWS_AS(FileHandle(-1, path, "H5Fopen"), Hdf5Error);

  // Handles are move-only owners: the moved-from one no longer closes the id.
  FileHandle a(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "H5Fopen");
  const hid_t id = a.get();
  FileHandle b = std::move(a);
  REQUIRE_FALSE(a.valid());
  REQUIRE(b.get() == id);
  REQUIRE(H5Iis_valid(id) > 0);
  b.close(path, "H5Fclose");
  REQUIRE(H5Iis_valid(id) <= 0);
}
