// Hostile `isac eval` input: each reproduces a defect of the bad-input
// campaign (an internal error, a misleading message) and pins the one-line
// EvalInputError that replaced it.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "engine/io/eval_json.hpp"

using namespace isac;

namespace {

std::string parse_error_of(const std::string& text) {
  try {
    io::parse_json_text(text, "in.json");
  } catch (const io::EvalInputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a number out of range is bad input with its place", "[eval][bad_input]") {
  // nlohmann throws out_of_range (not parse_error) for it: it was exit 1.
  CHECK(parse_error_of("{\n  \"params\": {\"kappa\": 1e400}\n}") ==
        "in.json:2:27: invalid JSON: number overflow parsing '1e400'");
  CHECK(parse_error_of("[1, -1e999]") ==
        "in.json:1:10: invalid JSON: number overflow parsing '-1e999'");
}

TEST_CASE("syntax errors keep their place; a long token is cut", "[eval][bad_input]") {
  CHECK(parse_error_of("{\"a\": tru}") ==
        "in.json:1:10: invalid JSON: syntax error while parsing value - invalid literal; last "
        "read: '\"a\": tru}'");
  const std::string huge = "[\"" + std::string(10'000'000, 'x');  // never closed
  const std::string message = parse_error_of(huge);
  CHECK(message.rfind("in.json:1:", 0) == 0);
  CHECK(message.size() < 300);
}

TEST_CASE("a directory is not read as empty JSON", "[eval][bad_input]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("isac_eval_dir_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string message;
  try {
    io::read_eval_input(dir.string());
  } catch (const io::EvalInputError& e) {
    message = e.what();
  }
  std::filesystem::remove_all(dir);
  CHECK(message == dir.string() + ": cannot read: is a directory");
  CHECK_THROWS_AS(io::read_eval_input(dir.string() + "/missing.json"), io::EvalInputError);
}
