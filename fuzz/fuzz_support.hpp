#pragma once
// What every fuzz target asserts: the code under test either succeeds or
// reports bad input the way the CLI turns into exit code 2 — a
// std::invalid_argument whose what() is one line. Any other exception (exit
// 1 from the CLI) or a message over several lines aborts, which libFuzzer
// reports as a crash with the input that caused it.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace isac::fuzz {

enum class Lines { one, many };

// `lines`: Lines::many for the job reader, which reports every problem of a
// file, one per line.
template <class F>
void expect_bad_input_only(F&& run, Lines lines = Lines::one) {
  try {
    run();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (lines == Lines::one && what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "bad-input message over several lines: %s\n", what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a bad-input error (the CLI would exit 1): %s\n", e.what());
    std::abort();
  }
}

}  // namespace isac::fuzz
