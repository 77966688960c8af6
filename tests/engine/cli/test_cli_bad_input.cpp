// Hostile use of the `isac` binary: damaged results files, outputs that
// cannot be written, malformed SDPA files, a full disk. Each gets one line
// and exit code 2, and no file is lost, truncated or half-written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "engine/io/results_file.hpp"
#include "tests/engine/cli/cli_support.hpp"
#include "tests/engine/io/results_damage.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

const char* kSmall =
    "realizations = 3\nseed = 9\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n";

void require_refused(const Output& o, const std::string& needle) {
  INFO(o.err);
  CHECK(o.code == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.find(needle) != std::string::npos);
}

}  // namespace

TEST_CASE("summary and export refuse a damaged results file and write nothing") {
  TempDir d;
  const std::string job = d.file("small.toml", kSmall);
  const std::string out = d.file("r.h5");
  REQUIRE(run_isac("run " + job + " -o " + out + " --quiet").code == 0);
  const std::string csv = d.file("out.csv");

  SECTION("an offset set to 1e15") {
    isac::io::test::set_value(out, "/results/energy_per_uav_offset", 1, 1e15);
    require_refused(run_isac("summary " + out), "energy_per_uav_offset");
    require_refused(run_isac("export " + out + " --csv -o " + csv), "energy_per_uav_offset");
    CHECK_FALSE(fs::exists(csv));
  }
  SECTION("a shortened dataset") {
    isac::io::test::resize_rows(out, "/results/sum_rate", 2);
    require_refused(run_isac("summary " + out + " --json"), "/results/sum_rate");
    require_refused(run_isac("export " + out + " --csv"), "/results/sum_rate");
  }
  SECTION("a deleted dataset, with an older export in place") {
    REQUIRE(run_isac("export " + out + " --csv -o " + csv).code == 0);
    const std::string before = file_bytes(csv);
    isac::io::test::delete_dataset(out, "/results/sum_rate");
    require_refused(run_isac("summary " + out), "/results/sum_rate is missing");
    require_refused(run_isac("export " + out + " --csv -o " + csv), "/results/sum_rate");
    CHECK(file_bytes(csv) == before);
  }
}

TEST_CASE("export never writes onto its own input") {
  TempDir d;
  const std::string out = d.file("r.h5");
  REQUIRE(run_isac("run " + d.file("small.toml", kSmall) + " -o " + out + " --quiet").code == 0);
  const std::string before = file_bytes(out);
  require_refused(run_isac("export " + out + " --csv -o " + out), "is the input file");
  // The same file under another name.
  require_refused(run_isac("export " + out + " --csv -o " + d.path.string() + "/./r.h5"),
                  "is the input file");
  CHECK(file_bytes(out) == before);
  REQUIRE(run_isac("summary " + out).code == 0);
}

TEST_CASE("output paths that cannot be written are bad input") {
  TempDir d;
  const std::string job = d.file("small.toml", kSmall);
  const std::string out = d.file("r.h5");
  require_refused(run_isac("run " + job + " -o ''"), "empty");
  CHECK_FALSE(fs::exists(".isac-tmp"));
  REQUIRE(run_isac("run " + job + " -o " + out + " --quiet").code == 0);
  require_refused(run_isac("export " + out + " --csv -o ''"), "empty");
  require_refused(run_isac("export " + out + " --csv -o /nonexistent/x.csv"), "does not exist");
  require_refused(run_isac("bf export-sdp --job " + job + " -o /nonexistent/x"), "does not exist");
  require_refused(run_isac("bf export-sdp --job " + job + " -o ''"), "empty");
  require_refused(run_isac("bf export-sdp --job " + job + " -o " + d.path.string()),
                  "is a directory");
  require_refused(run_isac("rl pendulum --steps 10 -o ''"), "empty");
}

TEST_CASE("a user's own file named like ours beside the output is left alone") {
  TempDir d;
  const std::string job = d.file("small.toml", kSmall);
  const std::string out = d.file("x.h5");
  const std::string mine = d.file("x.h5.tmp", "my notes\n");
  REQUIRE(run_isac("run " + job + " -o " + out + " --quiet").code == 0);
  CHECK(file_bytes(mine) == "my notes\n");
  CHECK_FALSE(fs::exists(isac::io::ResultsFile::temporary_path(out)));
}

TEST_CASE("isac sdp: a directory, miscounted lines and huge blocks are refused") {
  TempDir d;
  require_refused(run_isac("sdp " + d.path.string()), "is a directory");
  // 3 blocks declared, 2 sizes given: the c line must not become the third.
  require_refused(run_isac("sdp " + d.file("p.dat-s", "1\n3\n2 2\n1\n0 1 1 1 1\n")), "p.dat-s:3:");
  require_refused(run_isac("sdp " + d.file("q.dat-s", "1\n1\n2\n1\n0 1 1 1 1 7\n")), "q.dat-s:5:");
  require_refused(run_isac("sdp " + d.file("c.dat-s", "1\n1\n2\n1 2\n0 1 1 1 1\n")), "c.dat-s:4:");
  // Order 70000: n(n+1)/2 overflows int; the file is refused before any allocation.
  require_refused(run_isac("sdp " + d.file("big.dat-s", "1\n1\n70000\n1\n0 1 1 1 1\n")),
                  "big.dat-s:3:");
  const std::string memory = d.file("mem.dat-s", "1\n1\n40000\n1\n0 1 1 1 1\n");
  require_refused(run_isac("sdp " + memory), "memory");
}

TEST_CASE("isac rl takes --quiet like the other long-running commands") {
  const Output o = run_isac("rl pendulum --steps 200 --eval-episodes 1 --quiet --json");
  CHECK(o.code == 0);
  CHECK(o.err.empty());
  const Output loud = run_isac("rl pendulum --steps 200 --eval-episodes 1 --json");
  CHECK(loud.code == 0);
  CHECK_FALSE(loud.err.empty());
}

TEST_CASE("a full disk at creation is one line, exit 2, and leaves nothing") {
  // A file-size limit stands in for a full disk: writes past it fail with
  // EFBIG (SIGXFSZ ignored), as they fail with ENOSPC on a full file system.
  TempDir d;
  const std::string job = d.file("small.toml", kSmall);
  const std::string out = d.file("out.h5");
  const Output o =
      run_isac("run " + job + " -o " + out + " --quiet", "trap '' XFSZ; ulimit -f 64;");
  require_refused(o, "cannot be created");
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(isac::io::ResultsFile::temporary_path(out)));
}

TEST_CASE("a run that cannot fit on its disk is refused before anything is written") {
  // 10^7 jobs of 300 slots: about 463 GB. The file-size limit makes
  // sure that a machine with that much space would fail fast, not fill it.
  TempDir d;
  const std::string job =
      d.file("huge.toml", "realizations = 10000000\nslots = 300\nhorizon = 180\n");
  const std::string out = d.file("out.h5");
  const Output o = run_isac("run " + job + " -o " + out, "trap '' XFSZ; ulimit -f 20000;");
  require_refused(o, "needs about");
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(isac::io::ResultsFile::temporary_path(out)));
}

TEST_CASE("eval and sdp read a bounded input: /dev/zero is refused, saying the limit") {
  require_refused(run_isac("eval /dev/zero"), "/dev/zero: larger than 64 MB, the most isac eval");
  require_refused(run_isac("sdp /dev/zero"), "/dev/zero:0: larger than 256 MB, the most isac sdp");
}

TEST_CASE("eval refuses coordinates whose distances overflow, naming the key") {
  TempDir d;
  const std::string tail =
      R"("users": [[10, 0]], "user_uav": [0], "targets": [[20, 0]], "target_uav": [0],
         "nlos_user": [[[[0, 0]]]], "nlos_echo": [[[[0, 0]]]], "g": [[[1, 0]]],
         "isens": [[[[1, 0]]]]})";
  const Output ok = run_isac("eval " + d.file("ok.json", R"({"uavs": [[0, 0, 100]], )" + tail));
  INFO(ok.err);
  REQUIRE(ok.code == 0);
  CHECK(ok.out.find("null") == std::string::npos);
  require_refused(run_isac("eval " + d.file("far.json", R"({"uavs": [[1e200, 0, 100]], )" + tail)),
                  "far.json: uavs[0]: coordinates must be within +-1e9 m");
}

TEST_CASE(
    "an empty --shard and --shards 0 are refused, and validate reports every file it cannot "
    "split") {
  TempDir d;
  const std::string job = d.file("small.toml", kSmall);
  const std::string out = d.file("r.h5");
  require_refused(run_isac("run " + job + " -o " + out + " --shard ''"), "--shard ''");
  CHECK_FALSE(fs::exists(out));
  const Output zero = run_isac("validate " + job + " --shards 0");
  require_refused(zero, "--shards");
  CHECK(zero.err.size() < 200);
  const std::string other = d.file("other.toml", kSmall);
  const Output both = run_isac("validate " + job + " " + other + " --shards 13");
  INFO(both.err);
  CHECK(both.code == 2);
  CHECK(lines(both.err) == 3);
  CHECK(both.err.find(job + ": cannot split 3 jobs into 13 shards") != std::string::npos);
  CHECK(both.err.find(other + ": cannot split 3 jobs into 13 shards") != std::string::npos);
  CHECK(both.err.find("2 job files of 2 cannot be split into 13 shards") != std::string::npos);
  CHECK(lines(both.out) == 2);  // each file's summary line
}
