// Hostile job files: each reproduces a defect of the bad-input campaign or of
// fuzzing toml++ and pins the message that replaced it.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/sweep/job_file.hpp"

using namespace isac;

namespace {

const std::vector<std::string> kKnown{"fixed", "bfwot", "twobf", "proposed", "a2c"};
using Lines = std::vector<std::string>;

Lines problems_of(const std::string& text) {
  try {
    sweep::parse_job_file(text, "job.toml", kKnown);
  } catch (const sweep::JobFileError& e) {
    return e.problems();
  }
  return {};
}

}  // namespace

TEST_CASE("a key with a NUL is shown whole, escaped", "[job_file][bad_input]") {
  const Lines p = problems_of("\"slots\\u0000\" = 3\n");
  CHECK(p == Lines{R"(job.toml:1: "slots\u0000": unknown key; did you mean "slots"?)"});
  const std::string what =
      sweep::JobFileError(p).what();  // a C string: a raw NUL would end it early
  CHECK(what.size() == p.front().size());
}

TEST_CASE("area_size = 1e308 is an area, not a contradiction of end", "[job_file][bad_input]") {
  CHECK(problems_of("area_size = 1e308\n").empty());
  CHECK(problems_of("area_size = 1e308\nend = [0, 250, 150]\n") ==
        Lines{"job.toml:2: end: end is horizontally at start, so headings (measured from the "
              "direction start -> end) have no reference"});
}

TEST_CASE("a huge string is cut in the message", "[job_file][bad_input]") {
  const std::string huge(20'000'000, 'x');
  for (const std::string& text :
       {"bf_comm_step = \"" + huge + "\"\n", "algorithms = [\"" + huge + "\"]\n",
        "speed_max = \"" + huge + "\"\n", "\"" + huge + "\" = 1\n"}) {
    const Lines p = problems_of(text);
    REQUIRE(p.size() == 1);
    CHECK(p[0].size() < 400);
    CHECK(p[0].find("\"...") != std::string::npos);
  }
}

TEST_CASE("many problems: the first ones, then a count", "[job_file][bad_input]") {
  std::string text;
  for (int i = 0; i < 20'000; ++i) text += "unknown_" + std::to_string(i) + " = 1\n";
  const Lines p = problems_of(text);
  REQUIRE(p.size() == sweep::kShownProblems + 1);
  CHECK(p[0] == "job.toml:1: unknown_0: unknown key; did you mean \"antennas\"?");
  CHECK(p.back() ==
        "job.toml: and " + std::to_string(20'000 - sweep::kShownProblems) + " more problems");
}

// toml++ 3.3 reaches __builtin_unreachable (its whitespace test) on most
// non-ASCII characters outside strings, and asserts on `[#x`; fuzzing found
// both. The reader refuses them before toml++ sees them.
TEST_CASE("inputs that break toml++ are syntax errors", "[job_file][bad_input][toml]") {
  CHECK(problems_of("[#x") ==
        Lines{"job.toml:1: syntax: a table header `[` must be followed by a key"});
  CHECK(problems_of("seed = 1\n  [[ #x\n") ==
        Lines{"job.toml:2: syntax: a table header `[` must be followed by a key"});
  CHECK(problems_of("[") ==
        Lines{"job.toml:1: syntax: a table header `[` must be followed by a key"});
  CHECK(problems_of("a\xEF\xB4\xBF = 1\n") ==  // U+FD3F in a bare key
        Lines{"job.toml:1: syntax: a non-ASCII character outside a string or comment"});
  CHECK(problems_of("seed = 1\n\xC3\xA9 = 2\n") ==  // U+00E9
        Lines{"job.toml:2: syntax: a non-ASCII character outside a string or comment"});
}

TEST_CASE("non-ASCII text in strings and comments is still read", "[job_file][toml]") {
  // Comments, basic and literal strings, multi-line ones with quotes before
  // the closing delimiter, and nested arrays or inline tables at the start
  // of a line are not table headers.
  CHECK(problems_of("# café\nseed = 3 # naïve\n").empty());
  CHECK(problems_of("energy_preset = \"pap\\\"é\"\n") ==
        Lines{"job.toml:1: energy_preset: unknown value \"pap\\\"é\"; did you mean \"paper\"? "
              "(one of \"paper\", \"zeng2019\")"});
  CHECK(problems_of("energy_preset = 'é'\n").size() == 1);
  const Lines multi = problems_of("note = \"\"\"é \"\"\"\"\"\nnote2 = '''\né''\n'''\n");
  REQUIRE(multi.size() == 2);
  CHECK(multi[0].rfind("job.toml:1: note: unknown key", 0) == 0);
  CHECK(multi[1].rfind("job.toml:2: note2: unknown key", 0) == 0);
  CHECK(
      problems_of("cluster_centres = [\n  [125, 125],\n  [250, 400],\n  [375, 125],\n]\n").empty());
  CHECK(problems_of("x = [\n  {a = 1},\n  [ [1], [2] ],\n]\n").size() == 1);
}
