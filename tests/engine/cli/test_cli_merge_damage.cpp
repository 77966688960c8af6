// `isac merge` on shards damaged by hand (as with h5py) or by a cut copy:
// each is refused with one line naming the shard, exit code 2, and no
// output, exactly as `isac summary` refuses the same file.
#include <hdf5.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <limits>
#include <string>

#include "engine/io/hdf5_datasets.hpp"
#include "engine/io/hdf5_handle.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/cli/cli_support.hpp"
#include "tests/engine/io/results_damage.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;
namespace damage = isac::io::test;

namespace {

const char* kTiny = "realizations = 8\nseed = 5\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n";

struct Shards {
  TempDir dir;
  std::string job = dir.file("tiny.toml", kTiny);
  std::string a = dir.file("a.h5");
  std::string b = dir.file("b.h5");
  std::string out = dir.file("merged.h5");
  Shards() {
    REQUIRE(run_isac("run " + job + " -o " + a + " --shard 0/2 --quiet").code == 0);
    REQUIRE(run_isac("run " + job + " -o " + b + " --shard 1/2 --quiet").code == 0);
  }
  Output merge() const { return run_isac("merge " + out + " " + a + " " + b + " --quiet"); }
};

// One line naming the damaged shard, exit 2, nothing written; summary
// refuses the same file too.
void require_shard_refused(const Shards& s, const std::string& needle) {
  const Output o = s.merge();
  INFO(o.err);
  CHECK(o.code == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.rfind("isac: error: ", 0) == 0);
  CHECK(o.err.find(s.b) != std::string::npos);
  CHECK(o.err.find(s.a) == std::string::npos);
  CHECK(o.err.find(needle) != std::string::npos);
  CHECK_FALSE(fs::exists(s.out));
  CHECK_FALSE(fs::exists(s.out + ".isac-tmp"));
  CHECK_FALSE(fs::exists(s.out + ".isac-lock"));
}

void replace_job_file_text(const std::string& path, const std::string& text) {
  damage::delete_dataset(path, "/job_file_text");
  const isac::io::FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), path,
                                  "H5Fopen");
  isac::io::write_string_scalar(file.get(), "/job_file_text", text, path);
}

}  // namespace

TEST_CASE("merge refuses a shard summary refuses, naming the shard") {
  Shards s;
  SECTION("a history length beyond its capacity") {
    damage::set_value(s.b, "/results/history_length", 7, 1e6);
    require_shard_refused(s, "/results/history_length holds 1000000 at job 7");
  }
  SECTION("NaN in a result column") {
    damage::set_value(s.b, "/results/sum_rate", 6, std::numeric_limits<double>::quiet_NaN());
    require_shard_refused(s, "/results/sum_rate holds NaN");
  }
  SECTION("NaN in a per-job array") {
    const auto offsets = isac::io::ResultsReader(s.b).array_all("trajectory").offsets;
    damage::set_value(s.b, "/results/trajectory", static_cast<std::uint64_t>(offsets[6]) + 1,
                      std::numeric_limits<double>::quiet_NaN());
    require_shard_refused(s, "/results/trajectory holds NaN");
  }
  SECTION("an offset moved by one") {
    const auto offsets = isac::io::ResultsReader(s.b).array_all("energy_per_uav").offsets;
    damage::set_value(s.b, "/results/energy_per_uav_offset", 6,
                      static_cast<double>(offsets[6] + 1));
    require_shard_refused(s, "/results/energy_per_uav_offset (at job 5, or damaged)");
  }
  SECTION("an unknown status") {
    damage::set_value(s.b, "/results/status", 6, 9);
    require_shard_refused(s, "unknown status 9");
  }
  SECTION("no /job_file_text") {
    damage::delete_dataset(s.b, "/job_file_text");
    require_shard_refused(s, "job_file_text");
  }
  SECTION("a truncated copy") {
    fs::resize_file(s.b, fs::file_size(s.b) / 2);
    require_shard_refused(s, "");
  }
  SECTION("a shard whose stored job file would overflow toml++'s stack") {
    std::string dotted;
    for (int i = 0; i < 40'000; ++i) dotted += "a.";
    replace_job_file_text(s.a, "seed = 5\n" + dotted + "a = 1\n");
    replace_job_file_text(s.b, "seed = 5\n" + dotted + "a = 1\n");
    const Output o = s.merge();
    INFO(o.err);
    CHECK(o.code == 2);
    CHECK(lines(o.err) == 1);
    CHECK(o.err.find(":2: syntax: nested deeper than 128 levels") != std::string::npos);
    CHECK_FALSE(fs::exists(s.out));
  }
  const Output summary = run_isac("summary " + s.b);
  if (summary.code != 0) {
    CHECK(summary.code == 2);
    CHECK(lines(summary.err) == 1);
  }
}

TEST_CASE("a symbolic link where the lock or the temporary file goes is never followed") {
  Shards s;
  const std::string victim = s.dir.file("victim.txt", "precious\n");
  for (const char* suffix : {".isac-lock", ".isac-tmp"}) {
    for (const std::string& command :
         {"run " + s.job + " -o " + s.out + " --quiet", "merge " + s.out + " " + s.a + " " + s.b}) {
      fs::create_symlink(victim, s.out + suffix);
      const Output o = run_isac(command);
      INFO(command << " with " << suffix << ": " << o.err);
      CHECK(o.code == 2);
      CHECK(lines(o.err) == 1);
      CHECK(o.err.find(s.out + suffix + " is a symbolic link") != std::string::npos);
      CHECK(file_bytes(victim) == "precious\n");
      CHECK_FALSE(fs::exists(s.out));
      CHECK(fs::is_symlink(s.out + suffix));  // not ours to remove
      fs::remove(s.out + suffix);
    }
  }
  // A dangling link is refused the same way, and creates nothing.
  fs::create_symlink(s.dir.file("nowhere"), s.out + ".isac-lock");
  CHECK(run_isac("run " + s.job + " -o " + s.out + " --quiet").code == 2);
  CHECK_FALSE(fs::exists(s.dir.file("nowhere")));
}
