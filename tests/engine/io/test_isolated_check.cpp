// The isolated check (engine/io/isolated_check.hpp, results_check.hpp): a
// check that crashes, runs out of memory or of time in its child is a
// one-line "is damaged" refusal of the file; a refusal or a pass in the
// child is the parent's; a valid file passes.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include "engine/io/isolated_check.hpp"
#include "engine/io/results_check.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

IsolationLimits small_limits(unsigned wall_seconds = 20) {
  IsolationLimits limits;
  limits.memory_bytes = 256u << 20;
  limits.cpu_seconds = 1;
  limits.wall_seconds = wall_seconds;
  return limits;
}

// The message of the ResultsFileError `check` ends with in its child.
std::string refusal(const std::function<void()>& check,
                    const IsolationLimits& limits = small_limits()) {
  try {
    run_isolated("f.h5", limits, check);
  } catch (const ResultsFileError& e) {
    return e.what();
  }
  return "";
}

std::string valid_file(const TempDir& dir) {
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("valid.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  file.write(make_records(plan, {0, 1}));
  file.close();
  return path;
}

}  // namespace

TEST_CASE("a check killed by a signal is a one-line damage refusal", "[io][isolated]") {
  const std::string message = refusal([] { ::raise(SIGSEGV); });
  REQUIRE_THAT(message, Catch::StartsWith("f.h5: is damaged: ") &&
                            Catch::Contains("signal " + std::to_string(SIGSEGV)));
  REQUIRE(message.find('\n') == std::string::npos);
  REQUIRE_THAT(refusal([] { std::abort(); }), Catch::Contains("signal"));
}

TEST_CASE("a check that asks for too much memory is refused, not fatal", "[io][isolated]") {
  // A damaged object size: libhdf5's metadata cache once asked for a terabyte.
  const std::string message = refusal([] {
    std::vector<char> huge(std::size_t{1} << 36);
    huge[0] = 1;
  });
  // Under AddressSanitizer, its allocator reports and exits instead of
  // throwing: a child without a verdict.
  REQUIRE_THAT(message, Catch::StartsWith("f.h5: is damaged: reading it ") &&
                            (Catch::Contains("MiB") || Catch::Contains("signal") ||
                             Catch::Contains("without a verdict")));
}

TEST_CASE("a check past its CPU or wall time is refused", "[io][isolated]") {
  REQUIRE_THAT(refusal([] {
                 volatile std::uint64_t spins = 0;
                 for (;;) spins = spins + 1;
               }),
               Catch::StartsWith("f.h5: is damaged: ") && Catch::Contains("CPU"));
  REQUIRE_THAT(refusal([] { ::sleep(30); }, small_limits(2)),
               Catch::Contains("did not finish in 2 s"));
}

TEST_CASE("the child's refusal and other errors reach the parent unchanged", "[io][isolated]") {
  REQUIRE(refusal([] { throw ResultsFileError("f.h5", "is not ours"); }) == "f.h5: is not ours");
  REQUIRE_THROWS_WITH(
      run_isolated("f.h5", small_limits(), [] { throw std::invalid_argument("some other input"); }),
      "some other input");
  REQUIRE_THROWS_AS(run_isolated("f.h5", small_limits(), [] { throw std::logic_error("bug"); }),
                    std::runtime_error);
  REQUIRE_NOTHROW(run_isolated("f.h5", small_limits(), [] {}));
}

TEST_CASE("a valid results file passes the isolated check", "[io][isolated]") {
  TempDir dir;
  const std::string path = valid_file(dir);
  REQUIRE_NOTHROW(check_results_isolated(path));
  REQUIRE(ResultsReader(path).done()[1] == 1);
}

TEST_CASE("limits grow with the file and stay far below a terabyte", "[io][isolated]") {
  const IsolationLimits small = limits_for_file(100 << 10);
  const IsolationLimits large = limits_for_file(std::uint64_t{1157} << 20);
  REQUIRE(small.memory_bytes < large.memory_bytes);
  REQUIRE(large.memory_bytes > (std::uint64_t{2} << 30));
  REQUIRE(large.memory_bytes < (std::uint64_t{16} << 30));
  REQUIRE(large.cpu_seconds >= small.cpu_seconds);
  REQUIRE(large.wall_seconds > large.cpu_seconds);
}
