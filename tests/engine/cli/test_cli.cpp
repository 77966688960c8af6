// The `isac` binary as a user runs it: exit codes, refusals, determinism
// across thread counts, and kill -9 followed by --resume.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

const char* kSweep =
    "realizations = 40\nseed = 5\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n"
    "crb_threshold = [1e-6, 5e-6]\np_max_dbm = [25, 30]\n";

}  // namespace

TEST_CASE("help and version exit 0; bad flags exit 2 with one line") {
  CHECK(run_isac("--help").code == 0);
  CHECK(run_isac("--version").code == 0);
  const Output bad = run_isac("run --frobnicate");
  CHECK(bad.code == 2);
  CHECK(lines(bad.err) == 1);
  CHECK(run_isac("").code == 2);
  CHECK(run_isac("run x.toml -o y.h5 --threads 0").code == 2);
}

TEST_CASE("eval: an indent beyond 16 is a bad flag, not a heap over-read") {
  // nlohmann's serializer read past its buffer for --indent around 1100.
  TempDir d;
  const std::string in = d.file("in.json", "{}");
  for (const char* indent : {"2000", "100000", "-2"}) {
    const Output o = run_isac("eval " + in + " --indent " + indent);
    INFO(indent);
    CHECK(o.code == 2);
    CHECK(lines(o.err) == 1);
    CHECK(o.out.empty());
  }
  CHECK(run_isac("eval " + d.path.string() + " --indent 2").code == 2);  // a directory
}

TEST_CASE("an invalid job file is refused before anything is written") {
  TempDir d;
  const std::string job =
      d.file("bad.toml", "realizations = 2\ncrb_treshold = 1e-6\naltitude_min = 300\n");
  const std::string out = (d.path / "out.h5").string();
  const Output o = run_isac("run " + job + " -o " + out);
  CHECK(o.code == 2);
  CHECK(o.err.find("bad.toml:2: crb_treshold") != std::string::npos);
  CHECK(o.err.find("did you mean") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(isac::io::ResultsFile::temporary_path(out)));
  CHECK(run_isac("validate " + job).code == 2);
  CHECK(run_isac("run " + d.path.string() + "/missing.toml -o " + out).code == 2);
}

TEST_CASE("validate prints the size and the expected time of a valid sweep") {
  TempDir d;
  const std::string cheap = d.file("cheap.toml", kSweep);
  const std::string dear =
      d.file("dear.toml", std::string(kSweep) + "algorithms = [\"fixed\", \"proposed\"]\n");
  const Output a = run_isac("validate " + cheap), b = run_isac("validate " + dear);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(a.out.find("of CPU, ") != std::string::npos);
  CHECK(a.out.find(" thread") != std::string::npos);
  // 160 `proposed` jobs of 20 slots take minutes; 160 `fixed` jobs less than one.
  CHECK(a.out.find("about 0s of CPU") != std::string::npos);
  CHECK(std::regex_search(b.out, std::regex("about [1-9][0-9]*m[0-9]{2}s of CPU")));
}

TEST_CASE("results are identical for --threads 1 and --threads 2") {
  TempDir d;
  const std::string job = d.file("sweep.toml", kSweep);
  const std::string a = (d.path / "a.h5").string(), b = (d.path / "b.h5").string();
  REQUIRE(run_isac("run " + job + " -o " + a + " --threads 1 --quiet").code == 0);
  REQUIRE(run_isac("run " + job + " -o " + b + " --threads 2 --quiet").code == 0);
  require_same_results(a, b);

  // An existing file is never overwritten without --force...
  const Output again = run_isac("run " + job + " -o " + a + " --quiet");
  CHECK(again.code == 2);
  CHECK(again.err.find("--force") != std::string::npos);
  CHECK(run_isac("run " + job + " -o " + a + " --quiet --force").code == 0);
  // ...and a file of another job file is refused for --resume.
  const std::string other = d.file("other.toml", "realizations = 3\n");
  const Output foreign = run_isac("run " + other + " -o " + a + " --resume --quiet");
  CHECK(foreign.code == 2);
  CHECK(lines(foreign.err) == 1);
  require_same_results(a, b);
}

TEST_CASE("a run killed with SIGKILL resumes to the uninterrupted result") {
  TempDir d;
  const std::string job = d.file("long.toml",
                                 "realizations = 30000\nseed = 3\nslots = 20\nhorizon = 20\n"
                                 "end = [300, 250, 150]\n");
  const std::string full = (d.path / "full.h5").string();
  const std::string cut = (d.path / "cut.h5").string();
  REQUIRE(run_isac("run " + job + " -o " + full + " --quiet").code == 0);

  // Kill once the file exists and some batches are in, well before the end.
  // A machine fast enough to finish first still checks resume on a done file.
  const bool killed =
      run_isac_and_kill({"run", job, "-o", cut, "--quiet", "--threads", "2"}, cut, 400);
  REQUIRE(fs::exists(cut));

  std::size_t partial = 0;
  {
    const isac::io::ResultsReader r(cut);
    for (auto x : r.done()) partial += x;
  }
  INFO("jobs done when killed: " << partial);
  if (killed) CHECK(partial < 30000);
  const Output resumed = run_isac("run " + job + " -o " + cut + " --resume --quiet");
  REQUIRE(resumed.code == 0);
  require_same_results(full, cut);
}

TEST_CASE("summary and CSV export read a results file") {
  TempDir d;
  const std::string job = d.file("sweep.toml", kSweep);
  const std::string out = (d.path / "r.h5").string();
  REQUIRE(run_isac("run " + job + " -o " + out + " --quiet").code == 0);
  const Output s = run_isac("summary " + out);
  CHECK(s.code == 0);
  CHECK(s.out.find("crb_threshold") != std::string::npos);
  CHECK(s.out.find("sum_rate") != std::string::npos);
  const Output csv = run_isac("export " + out + " --csv");
  REQUIRE(csv.code == 0);
  CHECK(lines(csv.out) == 1 + 4 * 40);
  const std::string header = csv.out.substr(0, csv.out.find('\n'));
  for (const char* col : {"job", "algorithm", "realization", "crb_threshold", "p_max_dbm",
                          "sum_rate", "crb_satisfaction", "status"})
    CHECK(header.find(col) != std::string::npos);
  CHECK(run_isac("summary " + d.path.string() + "/nope.h5").code == 2);
  CHECK(run_isac("summary " + job).code == 2);
}
