// Hostile job files, hand-made and from fuzzing toml++: each pins the one
// clear message the reader gives for it.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// toml++ recurses once per key segment and per nesting level: 40 000 of
// them overflowed its stack. The guard refuses more than kTomlMaxNesting.
TEST_CASE("deep dotted keys, headers and nesting are refused, not a stack overflow",
          "[job_file][bad_input][toml]") {
  std::string dotted;
  for (int i = 0; i < 40'000; ++i) dotted += "a.";
  const std::string deep_key = "seed = 1\n" + dotted + "a = 1\n";
  const std::string deep_header = "seed = 1\n[" + dotted + "a]\n";
  const std::string deep_array_header = "seed = 1\n[[" + dotted + "a]]\n";
  const std::string deep_arrays = "seed = 1\nx = " + std::string(40'000, '[');
  std::string deep_tables = "seed = 1\nx = ";
  for (int i = 0; i < 40'000; ++i) deep_tables += "{a = ";
  for (const std::string& text :
       {deep_key, deep_header, deep_array_header, deep_arrays, deep_tables}) {
    CHECK(problems_of(text) ==
          Lines{"job.toml:2: syntax: nested deeper than 128 levels (key segments, tables, "
                "arrays and inline tables together)"});
  }
  // Levels add up: a header, a dotted key under it and an inline table.
  std::string half;
  for (int i = 0; i < 64; ++i) half += "b.";
  CHECK(problems_of("[" + half + "a]\n" + half + "c = {d = 1}\n").size() == 1);
  CHECK(problems_of("[" + half + "a]\n" + half + "c = {d = 1}\n")[0].rfind(
            "job.toml:2: syntax: nested deeper", 0) == 0);
  // Within the bound it is toml++ that reads the file (an unknown key here),
  // and dots in values, strings and quoted keys are no segments.
  CHECK(problems_of("[" + half + "a]\nc = 1\n").size() == 1);
  CHECK(problems_of("[" + half + "a]\nc = 1\n")[0].find("nested") == std::string::npos);
  std::string floats = "x = [";
  for (int i = 0; i < 1000; ++i) floats += "1.5, ";
  CHECK(
      problems_of(floats + "2.5]\ny = {a = 1.5, b = \"" + dotted + "\"}\n\"" + dotted + "\" = 1\n")
          .size() == 3);
}

// The fuzzer's crash regressions of the job reader, in every run of the suite
// too (the fuzz build is not part of it): each is one syntax problem.
TEST_CASE("every input under fuzz/crashes/job_file is a syntax problem", "[job_file][toml]") {
  const std::filesystem::path dir =
      std::filesystem::path(ISAC_SOURCE_DIR) / "fuzz/crashes/job_file";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    INFO(entry.path());
    const Lines p = problems_of(text.str());
    REQUIRE(p.size() == 1);
    CHECK(p[0].find(": syntax: ") != std::string::npos);
    ++files;
  }
  CHECK(files >= 4);
}
