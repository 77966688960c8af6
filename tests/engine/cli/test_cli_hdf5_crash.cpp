// Results files on which libhdf5 1.10.8 itself crashes (a null read decoding
// a shared message) or asks for a terabyte (its metadata cache), found by
// fuzz_results_bytes and fuzz_merge (fuzz/crashes/<target>/), kept here as
// the damaged files they made (hdf5_crashes/<target>-<input>.h5): summary, export, merge and
// run --resume refuse each with one line and exit 2, through the isolated
// check (engine/io/results_check.hpp), and leave the file as it was.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

// The sweep the fuzzers' files come from (fuzz/results_base.cpp).
const char* kFuzzJob =
    "realizations = 3\nseed = 4\nslots = [4, 5]\nhorizon = 5\nend = [60, 250, 150]\n"
    "algorithms = [\"fixed\"]\n";

void require_refused(const Output& o, const std::string& file) {
  INFO(o.err);
  CHECK(o.code == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.find(file + ": ") != std::string::npos);
  CHECK(o.out.empty());
}

}  // namespace

TEST_CASE("files that crash libhdf5 are refused in one line, exit 2, unchanged", "[cli][hdf5]") {
  const fs::path crashes = fs::path(ISAC_SOURCE_DIR) / "tests/engine/cli/hdf5_crashes";
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(crashes)) {
    ++files;
    TempDir dir;
    const std::string file = dir.file("damaged.h5");
    fs::copy_file(e.path(), file);
    const std::string before = file_bytes(file);
    INFO(e.path().string());
    require_refused(run_isac("summary " + file), file);
    require_refused(run_isac("export " + file + " --csv"), file);
    const std::string merged = dir.file("merged.h5");
    require_refused(run_isac("merge " + merged + " " + file + " --partial --quiet"), file);
    CHECK_FALSE(fs::exists(merged));
    const std::string job = dir.file("fuzz.toml", kFuzzJob);
    require_refused(run_isac("run " + job + " -o " + file + " --resume --quiet"), file);
    CHECK(file_bytes(file) == before);
  }
  REQUIRE(files >= 2);
}
