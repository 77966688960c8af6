#include "experiments/bench/job_range.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/sweep/job_file.hpp"

namespace isac::bench {
namespace {

[[noreturn]] void fail(const char* program, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", program, message.c_str());
  std::exit(2);
}

int to_int(const char* program, const std::string& option, const std::string& text) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  fail(program, option + " takes an integer, not '" + text + "'");
}

}  // namespace

JobRange read_job_range(int argc, char** argv, const char* program, const OptionParser& options) {
  if (argc < 2 || argv[1][0] == '-')
    fail(program, "usage: " + std::string(program) + " JOB.toml [--first R] [--jobs N] [options]");
  JobRange out;
  int jobs = -1;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail(program, a + " needs a value");
      return argv[++i];
    };
    if (a == "--first")
      out.first = to_int(program, a, value());
    else if (a == "--jobs")
      jobs = to_int(program, a, value());
    else {
      bool known = false;
      try {
        known = options && options(a, value);
      } catch (const std::invalid_argument&) {
        fail(program, a + ": '" + argv[i] + "' is not a number");
      } catch (const std::out_of_range&) {
        fail(program, a + ": '" + argv[i] + "' is out of range");
      }
      if (!known) fail(program, "unknown option " + a);
    }
  }
  try {
    out.plan = sweep::load_job_file(argv[1], catalog::algorithm_names());
  } catch (const std::exception& e) {
    fail(program, e.what());
  }
  out.jobs = jobs < 0 ? out.plan.realizations - out.first : jobs;
  if (out.first < 0 || out.jobs <= 0 || out.first + out.jobs > out.plan.realizations)
    fail(program, "realizations " + std::to_string(out.first) + ".." +
                      std::to_string(out.first + out.jobs - 1) + " are not in the job file's 0.." +
                      std::to_string(out.plan.realizations - 1));
  return out;
}

}  // namespace isac::bench
