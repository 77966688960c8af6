// A sweep split across "machines" as a user runs it: `isac run --shard I/N`
// into shard files (one killed with SIGKILL and resumed), `isac merge`, and
// every refusal of merge and of --resume, each one line with exit code 2.
#include <hdf5.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "engine/io/hdf5_attributes.hpp"
#include "engine/io/hdf5_handle.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

// 6000 `fixed` jobs: long enough (a second or more per shard) for a kill to
// land mid-shard.
const char* kShardSweep =
    "realizations = 1500\nseed = 11\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n"
    "algorithms = [\"fixed\"]\ncrb_threshold = [1e-6, 5e-6]\np_max_dbm = [25, 30]\n";

struct Sweep {
  TempDir dir;
  std::string job = dir.file("sweep.toml", kShardSweep);
  std::string whole = dir.file("whole.h5");
  std::string shard(int i) const { return dir.file("shard_" + std::to_string(i) + ".h5"); }
};

std::string shards(const Sweep& s, std::initializer_list<int> which) {
  std::string list;
  for (int i : which) {  // appended in two steps: GCC 12 misreports " " + string (-Wrestrict)
    list += ' ';
    list += s.shard(i);
  }
  return list;
}

// The one-line refusal every bad merge or resume must give.
void require_refusal(const Output& o, const std::string& needle) {
  INFO(o.err);
  CHECK(o.code == 2);
  CHECK(lines(o.err) == 1);
  CHECK(o.err.find(needle) != std::string::npos);
}

// Pretends a file came from another build, as a copy made by a different
// compiler or commit would.
void rewrite_build_version(const std::string& path, const std::string& version) {
  const isac::io::FileHandle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), path,
                                  "H5Fopen");
  REQUIRE(H5Adelete(file.get(), "build_version") >= 0);
  isac::io::write_attribute(file.get(), "build_version", version, path);
}

std::size_t done_count(const std::string& path) {
  const isac::io::ResultsReader r(path);
  std::size_t n = 0;
  for (auto d : r.done()) n += d;
  return n;
}

}  // namespace

TEST_CASE("three shards, one killed with SIGKILL and resumed, merge to the one-machine run") {
  Sweep s;
  REQUIRE(run_isac("run " + s.job + " -o " + s.whole + " --quiet").code == 0);

  const Output split = run_isac("validate " + s.job + " --shards 3");
  REQUIRE(split.code == 0);
  CHECK(split.out.find("shard 2/3: jobs ") != std::string::npos);
  CHECK(lines(split.out) == 4);

  REQUIRE(run_isac("run " + s.job + " -o " + s.shard(0) + " --shard 0/3 --quiet").code == 0);
  REQUIRE(
      run_isac("run " + s.job + " -o " + s.shard(2) + " --shard 2/3 --quiet --threads 1").code ==
      0);
  const bool killed = run_isac_and_kill(
      {"run", s.job, "-o", s.shard(1), "--shard", "1/3", "--quiet", "--threads", "2"}, s.shard(1),
      150);
  const std::size_t before = done_count(s.shard(1));
  INFO("killed: " << killed << ", jobs of shard 1 done then: " << before);

  // A shard file reads like any results file, before and after completion.
  const Output partial_summary = run_isac("summary " + s.shard(1));
  CHECK(partial_summary.code == 0);
  CHECK(partial_summary.out.find("shard 1/3") != std::string::npos);
  // The shard is known from the file: --resume needs no --shard.
  REQUIRE(run_isac("run " + s.job + " -o " + s.shard(1) + " --resume --quiet").code == 0);
  const std::size_t shard1 = done_count(s.shard(1));
  CHECK(shard1 > 0);
  const Output csv = run_isac("export " + s.shard(1) + " --csv");
  REQUIRE(csv.code == 0);
  CHECK(lines(csv.out) == 1 + shard1);

  const std::string merged = s.dir.file("merged.h5");
  const Output merge = run_isac("merge " + merged + shards(s, {2, 0, 1}));
  INFO(merge.err);
  REQUIRE(merge.code == 0);
  require_same_results(s.whole, merged);
  CHECK(done_count(s.shard(0)) + shard1 + done_count(s.shard(2)) == done_count(s.whole));

  // Provenance of every run is kept: 3 shards, shard 1 written twice if killed.
  const Output summary = run_isac("summary " + merged);
  REQUIRE(summary.code == 0);
  const std::string first_line = summary.out.substr(0, summary.out.find('\n'));
  CHECK(first_line.find("provenance: job file") == 0);
  CHECK(first_line.find("all 6000 jobs") != std::string::npos);
  CHECK(first_line.find(killed ? "4 runs" : "3 runs") != std::string::npos);
  const isac::io::ResultsReader reader(merged);
  const isac::io::Provenance p =
      isac::io::read_provenance(reader.hdf5_id(), reader.job_count(), merged);
  REQUIRE(p.runs.size() == (killed ? 4u : 3u));
  if (killed) CHECK(p.runs[1].end.empty());  // the killed run never ended
  CHECK(p.build == isac::io::this_build());
}

TEST_CASE("merge refuses foreign, mixed, overlapping and missing shards; --partial resumes") {
  Sweep s;
  REQUIRE(run_isac("run " + s.job + " -o " + s.whole + " --quiet").code == 0);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(run_isac("run " + s.job + " -o " + s.shard(i) + " --shard " + std::to_string(i) +
                     "/3 --quiet")
                .code == 0);
  }
  const std::string out = s.dir.file("out.h5");

  SECTION("shards of different job files") {
    const std::string other_job =
        s.dir.file("other.toml", std::string(kShardSweep) + "antennas = 4\n");
    const std::string other = s.dir.file("other_1.h5");
    REQUIRE(run_isac("run " + other_job + " -o " + other + " --shard 1/3 --quiet").code == 0);
    require_refusal(run_isac("merge " + out + shards(s, {0, 2}) + " " + other),
                    "different job files");
  }
  SECTION("shards of different builds, unless --allow-mixed-builds") {
    rewrite_build_version(s.shard(2), "v0.0.0-other");
    require_refusal(run_isac("merge " + out + shards(s, {0, 1, 2})), "--allow-mixed-builds");
    REQUIRE(
        run_isac("merge " + out + shards(s, {0, 1, 2}) + " --allow-mixed-builds --quiet").code ==
        0);
    require_same_results(s.whole, out);
  }
  SECTION("overlapping shards") {
    require_refusal(run_isac("merge " + out + shards(s, {0, 1, 1, 2})), "overlap");
    require_refusal(run_isac("merge " + out + shards(s, {0, 1, 2}) + " " + s.whole), "overlap");
  }
  SECTION("a missing shard is refused naming its jobs; --partial merges the rest") {
    const isac::io::ResultsReader r(s.shard(1));
    const isac::io::ShardRange range =
        isac::io::read_provenance(r.hdf5_id(), r.job_count(), s.shard(1)).shard;
    const std::string jobs =
        std::to_string(range.begin) + "-" + std::to_string(range.end - 1) + " (in no shard given)";
    require_refusal(run_isac("merge " + out + shards(s, {0, 2})), jobs);
    CHECK_FALSE(fs::exists(out));

    const Output partial = run_isac("merge " + out + shards(s, {0, 2}) + " --partial");
    REQUIRE(partial.code == 0);
    CHECK(done_count(out) == done_count(s.whole) - range.size());
    // The merged file is completed like any interrupted run.
    REQUIRE(run_isac("run " + s.job + " -o " + out + " --resume --quiet").code == 0);
    require_same_results(s.whole, out);
  }
  SECTION("a shard that is not finished counts as missing") {
    const std::string cut = s.dir.file("cut_1.h5");
    run_isac_and_kill({"run", s.job, "-o", cut, "--shard", "1/3", "--quiet", "--threads", "1"}, cut,
                      0);
    REQUIRE(fs::exists(cut));
    if (done_count(cut) < done_count(s.shard(1))) {
      require_refusal(run_isac("merge " + out + " " + s.shard(0) + " " + cut + " " + s.shard(2)),
                      "not done in " + cut);
    }
  }
  SECTION("--resume by another build warns, and refuses with --strict") {
    rewrite_build_version(s.shard(1), "v0.0.0-other");
    const Output strict = run_isac("run " + s.job + " -o " + s.shard(1) + " --resume --strict");
    require_refusal(strict, "--strict");
    const Output warned = run_isac("run " + s.job + " -o " + s.shard(1) + " --resume --quiet");
    CHECK(warned.code == 0);
    CHECK(warned.err.find("warning") != std::string::npos);
    CHECK(warned.err.find("v0.0.0-other") != std::string::npos);
  }
  SECTION("--shard must name a shard, and the file's own on --resume") {
    require_refusal(run_isac("run " + s.job + " -o " + out + " --shard 3/3"), "--shard '3/3'");
    require_refusal(run_isac("run " + s.job + " -o " + out + " --shard 1"), "--shard '1'");
    require_refusal(run_isac("run " + s.job + " -o " + s.shard(1) + " --shard 2/3 --resume"),
                    "holds shard 1/3");
    require_refusal(run_isac("validate " + s.job + " --shards 7000"), "cannot split");
  }
}
